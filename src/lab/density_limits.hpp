#pragma once
// The DEM material's own densest and loosest packings (DESIGN.md section 4): relative density
// is defined against them, not against the lab's e_min/e_max (spheres pack differently from
// sand). Fixed protocol, per material, grading, size scale, geometry and consolidation stress:
// specimens from one reference seed compressed isotropically to sigma'_3c by the servo with
// friction mu_prep in {0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0}: e(0) is e_min, e(1.0) is e_max, and the
// table e(mu_prep) gives the preparation friction for any target Dr. Measured once and kept in
// a cache directory (a YAML file named by the inputs' fingerprint).
#include <string>
#include <utility>
#include <vector>

#include "io/replica_spec.hpp"

namespace liq::lab {

struct DensityLimits {
  std::string key;  // fingerprint of the inputs
  double e_min = 0, e_max = 0;
  std::vector<std::pair<double, double>> table;  // (mu_prep, e), increasing in both
  long measured_steps = 0;  // DEM steps spent measuring them now (0: from the cache or frozen)
  double void_ratio(double relative_density) const { return e_max - relative_density * (e_max - e_min); }
  double relative_density(double e) const { return (e_max - e) / (e_max - e_min); }
  double mu_for_void_ratio(double e) const;  // inverse of the table, clamped
};

// Cache directory: the config's cache_dir, else $LIQ_CACHE_DIR, else $XDG_CACHE_HOME/liq,
// else $HOME/.cache/liq, else /tmp/liq-cache.
std::string cache_directory(const std::string& configured);

// Loads the limits from the cache or measures them (and stores them); `log` gets one line per
// measured point when not null.
DensityLimits density_limits(const io::MaterialSpec& m, const io::SpecimenSpec& s, double sigma3,
                             const std::string& cache_dir, void (*log)(const std::string&));

}  // namespace liq::lab
