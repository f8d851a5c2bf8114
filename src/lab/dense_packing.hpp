#pragma once
// A dense random periodic packing by a fixed protocol: random sequential addition at a low
// solid fraction, then isotropic compression of the periodic cell (prescribed strain rate,
// local damping) to the target solid fraction, then a short relaxation at fixed volume.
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
  std::uint64_t seed = 1;
};

struct DensePackingReport {
  long steps = 0;
  double coordination = 0;  // Z = 2C/N at the end
};

io::SpherePacking make_dense_packing(const DensePackingSpec& spec, DensePackingReport* report);

}  // namespace liq::lab
