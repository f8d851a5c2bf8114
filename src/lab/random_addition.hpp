#pragma once
// Random sequential addition: spheres placed one by one at uniform random positions, rejecting
// any that would overlap an earlier one, in a periodic cuboid or inside a cylinder (axis z,
// wall clearance = radius), largest first. The starting point of every packing protocol.
#include <vector>

#include "dem/types.hpp"
#include "stats/random.hpp"

namespace liq::lab {

struct Region {
  bool periodic = true;
  dem::Vec3 box = dem::Vec3::Zero();  // periodic cell [0, box)
  double radius = 0, height = 0;      // cylinder centred on (radius, radius), z in [0, height]
};

// Throws std::runtime_error when a sphere finds no room after many attempts.
std::vector<dem::Vec3> random_addition(const std::vector<double>& radii, const Region& region,
                                       stats::Random& rng);

}  // namespace liq::lab
