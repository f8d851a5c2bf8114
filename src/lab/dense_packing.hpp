#pragma once
// A dense random periodic packing by a fixed protocol: random sequential addition at a low
// solid fraction, isotropic compression of the periodic cell (prescribed strain increment per
// step, local damping) to the target solid fraction, then relaxation at fixed volume until the
// packing is in static equilibrium (unbalanced-force ratio below relax_ratio).
// Used by the benchmark and as the starting point of periodic specimens.
#include <cstdint>

#include "io/packing_file.hpp"

namespace liq::lab {

struct DensePackingSpec {
  std::size_t particles = 10000;
  double r_min = 1.25e-3;         // m, radii uniform in [r_min, r_max]
  double r_max = 1.75e-3;         // m
  double density = 2640;          // kg/m3
  double solid_fraction = 0.64;   // target
  double kn = 3e8;                // N/m, during compression (ks = kn)
  double mu = 0.0;                // friction during compression
  double start_fraction = 0.25;   // solid fraction of the random addition
  double strain_per_step = 1e-5;  // compression strain increment per step
  double relax_ratio = 1e-3;      // stop relaxing when mean |net force| / mean contact force
  long relax_max_steps = 400000;  // is below this, or after this many steps
  std::uint64_t seed = 1;
};

struct DensePackingReport {
  long steps = 0;
  double coordination = 0;      // Z = 2C/N at the end
  double unbalanced_ratio = 0;  // mean |net force| / mean contact normal force at the end
};

io::SpherePacking make_dense_packing(const DensePackingSpec& spec, DensePackingReport* report);

}  // namespace liq::lab
