#pragma once
// The current contacts of a system, as the measures see them: particle pairs (and optionally
// wall contacts) with their unit normal, branch vector and normal force. The normal force is
// the spring part, kn*d for the linear law, i.e. the quasi-static contact force (with local
// damping only, as in the paper, it is the whole normal force); the shear force is the one the
// tangential law's history holds.
#include <cstdint>
#include <vector>

#include "dem/system.hpp"

namespace liq::measure {

struct Contact {
  std::uint32_t i = 0;        // particle index
  std::int64_t j = -1;        // partner particle index, or -1 for a wall
  dem::Vec3 n = dem::Vec3::Zero();  // unit normal, from i to j (or to the wall)
  dem::Vec3 l = dem::Vec3::Zero();  // branch vector i -> j centre (or to the contact point), m
  double fn = 0;              // normal spring force, N
  dem::Vec3 fs = dem::Vec3::Zero();  // shear spring force on the second body (j or the wall), N
};

std::vector<Contact> current_contacts(const dem::System& s, bool with_walls = false);

}  // namespace liq::measure
