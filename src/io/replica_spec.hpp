#pragma once
// A replica configuration (one virtual cyclic or monotonic triaxial test), typed and validated.
// Parsed from YAML by read_replica_spec(); the keys, units and ranges are listed in README.md.
// Units: SI (m, kg, s, Pa); stresses positive in compression.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dem/models/registry.hpp"

namespace liq::io {

struct GradingSpec {
  // Either a sieve table (size m, percent passing by mass) or D10/Cu/Cc.
  std::vector<std::pair<double, double>> sieve;
  double d10 = 0, cu = 0, cc = 0;  // m, -, -
};

struct MaterialSpec {
  std::string name;
  std::string file;             // where it was read from
  double specific_gravity = 0;  // Gs (lab, Table 1)
  double lab_e_min = 0, lab_e_max = 0;
  GradingSpec grading;
  double particle_density = 0;  // kg/m3
  dem::ContactModelSpec contact;
  dem::ContactModelSpec wall_contact;
  double local_damping = 0;     // Cundall alpha, [0, 1)
  // Particle effects (dem/effect.hpp), each validated against its declaration; none by default.
  struct Effect {
    std::string name;
    dem::LawParams params;
  };
  std::vector<Effect> effects;
};

struct SpecimenSpec {
  std::string geometry;  // "periodic" | "cylinder"
  long particles = 0;    // periodic: number of particles
  double diameter = 0, height = 0;  // cylinder, m
  double size_scale = 1;            // grading sizes are multiplied by this
  double relative_density = 0.5;    // target Dr against the DEM's own e_min/e_max
  std::string preparation;          // "friction" | "radius_expansion"
  long seed = 1;
  long measurement_spheres = 5;
  // The DEM density limits as a table [mu_prep, void ratio] instead of measuring them: a
  // calibration freezes them while its trial points change the contact law, so every trial
  // prepares the same packings at the same target void ratio (common random numbers).
  std::vector<std::pair<double, double>> density_limits;
  // The contact law the packing is prepared with (and its density limits measured with), the
  // material's own from consolidation on: a calibration's trial points then shear one packing.
  std::optional<dem::ContactModelSpec> preparation_contact;
};

struct ConsolidationSpec {
  double sigma3 = 100e3;     // effective confining stress, Pa
  double servo_alpha = 0.5;  // stress release factor of the servo gain
  double tolerance = 0.01;   // relative stress error to accept the stage
};

struct StaticShearSpec {
  double q = 0;           // static deviator q_s, Pa
  std::string drainage;   // "drained" | "undrained" (paper_pfc: as the paper's PFC samples)
};

// The lab's pore-fluid boundary during undrained loading (src/lab/drainage.hpp).
struct DrainageSpec {
  std::string law = "undrained";
  dem::LawParams params;  // validated against the law's declaration, defaults filled
};

struct LoadingSpec {
  std::string test;       // "cyclic" | "monotonic"
  std::string waveform;   // "biased_sine" | "two_way_sine" | "csv"
  double frequency = 1;   // Hz (physical)
  double amplitude = 0;   // sigma_d, Pa
  long cycles = 100;      // cycle limit
  std::string history;    // CSV file for "csv" (time s, q Pa), resolved against the config
  double axial_strain = 0.05;  // monotonic: target axial strain
  double strain_rate = 0.005 / 60.0;  // monotonic: the lab's axial strain rate, 1/s
};

struct CriteriaSpec {
  std::string primary;  // "auto" | "ru" | "double_amplitude" | "single_amplitude" | "peak_strain"
  double ru = 0.95;
  double double_amplitude = 0.05;
  double single_amplitude = 0.025;
  double peak_strain = 0.025;
};

struct TimeScalingSpec {
  double inertial_bound = 1e-3;
  double periods_T1 = 20;
};

struct TimestepSpec {
  double safety = 0.2;
  double dt = 0;  // s, 0 = automatic
  std::string dt_where;  // "file:line: key 'timestep.dt'": the stable-step check reports it
};

struct OutputSpec {
  double interval = 0.05;         // cycles between interval records (monotonic: axial strain)
  std::vector<double> vtk_cycles;  // snapshot cycles
  std::string vtk_dir;             // "" = no snapshots
};

struct ReplicaSpec {
  std::string file;           // the config file
  std::string source_yaml;    // the config file's text, as given
  std::vector<std::string> overrides;  // `--set key=value`, applied over source_yaml
  std::string resolved_yaml;  // every parameter, defaults included
  MaterialSpec material;
  SpecimenSpec specimen;
  ConsolidationSpec consolidation;
  StaticShearSpec static_shear;
  LoadingSpec loading;
  DrainageSpec drainage;
  CriteriaSpec criteria;
  TimeScalingSpec time_scaling;
  TimestepSpec timestep;
  OutputSpec output;
  std::string cache_dir;  // DEM density limits; "" = default (~/.cache/liq)
};

// Reads and validates a replica config; throws ConfigError (file, line, key, valid range).
ReplicaSpec read_replica_spec(const std::string& file, const std::vector<std::string>& overrides = {});
MaterialSpec read_material_spec(const std::string& file);

}  // namespace liq::io
