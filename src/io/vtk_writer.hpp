#pragma once
// VTK XML PolyData (.vtp) and collection (.pvd) files, ASCII, readable by ParaView without
// plugins: particles as points (radius, velocity, id and, where given, the particle stress
// tensor, Pa) and the contact network as lines (normal force magnitude).
#include <string>
#include <utility>
#include <vector>

#include "dem/types.hpp"

namespace liq::io {

struct VtkParticles {
  std::vector<dem::Vec3> x, v;
  std::vector<double> r;
  std::vector<long> id;
  std::vector<dem::Mat3> stress;  // empty, or one per particle (Pa, compression positive)
};
struct VtkContacts {
  std::vector<std::pair<dem::Vec3, dem::Vec3>> ends;
  std::vector<double> force;  // N
};

void write_vtp(const std::string& path, const VtkParticles& p);
void write_vtp(const std::string& path, const VtkContacts& c);
// A time series: (time, file name relative to the .pvd) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps);

}  // namespace liq::io
