#pragma once
// Sphere packing files: a header line with the box bounds `xlo xhi ylo yhi zlo zhi`, then one
// sphere per line `x y z r`, all in metres; '#' starts a comment. The same file feeds our
// benchmark and the peer decks (bench/peers), so the peers run the very same packing.
#include <string>
#include <vector>

#include "dem/types.hpp"

namespace liq::io {

struct SpherePacking {
  dem::Vec3 lo = dem::Vec3::Zero(), hi = dem::Vec3::Zero();  // box bounds, m
  std::vector<dem::Vec3> x;                                   // centres, m
  std::vector<double> r;                                      // radii, m
  dem::Vec3 size() const { return hi - lo; }
};

SpherePacking read_packing(const std::string& path);  // throws std::runtime_error with line
void write_packing(const std::string& path, const SpherePacking& packing);

}  // namespace liq::io
