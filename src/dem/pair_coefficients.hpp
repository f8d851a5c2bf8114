#pragma once
// Per-pair constants, derived once when a pair enters the neighbour list (never per step).
// Each slot of the contact model fills the fields it owns, in slot order: the normal law
// sets kn, the tangential law ks, the damping law cn and cs, the rolling law kr. A law whose
// stiffness depends on the overlap (Hertz-Mindlin) keeps its constant factor in kn or ks and
// reports its tangent stiffness through the contact state.
#include "dem/lanes.hpp"

namespace liq::dem {

struct PairCoefficients {
  double rbar = 0;   // r_i r_j/(r_i + r_j), m (r_i against a wall)
  double mstar = 0;  // m_i m_j/(m_i + m_j), kg (m_i against a wall)
  double kn = 0;     // normal stiffness, N/m
  double ks = 0;     // shear stiffness, N/m
  double cn = 0;     // normal dashpot, N s/m
  double cs = 0;     // shear dashpot, N s/m
  double kr = 0;     // rolling stiffness, N m/rad
  bool rigid_partner = false;  // j is a wall (rigid): a law of elastic moduli uses the sphere's alone
};

// The per-step view of the constants a law uses: one contact (T = double) or a lane pack.
template <class T>
struct Coeff {
  T kn, ks, cn, cs, kr;
  T rbar;
};
inline Coeff<double> coeff_of(const PairCoefficients& c) {
  return {c.kn, c.ks, c.cn, c.cs, c.kr, c.rbar};
}

// Contact laws keep at most this many history values per contact, over all slots.
inline constexpr int kMaxHistory = 12;

}  // namespace liq::dem
