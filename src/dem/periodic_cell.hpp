#pragma once
// Orthorhombic periodic cell [0, L) with prescribed axial strain rates (DESIGN.md section 3).
// Deformation is affine: over a step every position is scaled by L(t+dt)/L(t) = 1 + rate*dt and
// the particles' own (fluctuating) motion is added on top. A controller may set `rate` before
// every step; `rate_prev` is the one that moved the last step.
#include <array>

#include "dem/types.hpp"

namespace liq::dem {

struct PeriodicCell {
  Vec3 L = Vec3::Ones();          // box lengths, m
  Vec3 rate = Vec3::Zero();       // Ldot/L per axis for the coming step, 1/s
  Vec3 rate_prev = Vec3::Zero();  // Ldot/L of the step just taken, 1/s

  double volume() const { return L.x() * L.y() * L.z(); }

  // Image code of a neighbour's periodic image: s in {-1,0,1}^3, code 13 = no shift.
  static constexpr int code(int sx, int sy, int sz) { return (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1); }
  static constexpr int kNoShift = 13;
  std::array<Vec3, 27> shifts() const {
    std::array<Vec3, 27> s;
    for (int c = 0; c < 27; ++c)
      s[c] = Vec3((c % 3 - 1) * L.x(), ((c / 3) % 3 - 1) * L.y(), (c / 9 - 1) * L.z());
    return s;
  }
};

}  // namespace liq::dem
