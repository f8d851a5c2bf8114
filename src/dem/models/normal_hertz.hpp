#pragma once
// Hertz normal spring (Hertz 1882; Johnson 1985, Contact Mechanics ch. 4; the Hertz-Mindlin
// model of PFC "hertz", LIGGGHTS "hertz", Chung & Ooi 2011 benchmarks):
//   Fn = (4/3) E* sqrt(R*) d^(3/2),   a = sqrt(R* d),   dFn/dd = 2 E* a,
//   1/E* = (1 - nu^2)/E per sphere (twice that for two like spheres; once against a rigid wall),
//   E = 2 G (1 + nu),  R* = Rbar = r_i r_j/(r_i + r_j) (r_i against a wall).
// Strain energy (8/15) E* sqrt(R*) d^(5/2). A normal impact lasts
//   t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5).
// Physical meaning: the contact stiffness grows as p'^(1/3), so the skeleton's small-strain
// modulus grows with confinement as G0 ~ p'^(1/3) (sands show ~p'^0.5; the difference is the
// known limit of smooth elastic spheres). Limits: elastic, no adhesion; with the linear model's
// scaled stiffnesses the material calibration changes (calibrate G to the CU modulus).
// The pair constant kn holds (4/3) E* sqrt(R*) (N/m^1.5), not a stiffness.
#include <cmath>
#include <vector>

#include "dem/contact_state.hpp"
#include "dem/models/law_params.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct HertzNormal {
  static constexpr Slot kSlot = Slot::normal;
  static constexpr const char* kName = "hertz";
  static std::vector<ParamInfo> parameters() {
    ParamInfo G{"G", "Pa", 1e3, 1e13, 0.0, true, "particle shear modulus"};
    ParamInfo nu{"nu", "1", 0.0, 0.499, 0.25, false, "particle Poisson's ratio"};
    G.prior_lo = 1e8, G.prior_hi = 3e10;  // scaled DEM moduli up to quartz's 31 GPa
    nu.prior_lo = 0.1, nu.prior_hi = 0.3;
    return {G, nu};
  }
  explicit HertzNormal(const LawParams& p);
  HertzNormal(double shear_modulus, double poisson);

  double G = 0, nu = 0.25;

  // E* of the pair: two like spheres, or one sphere against a rigid wall.
  double contact_modulus(bool rigid_partner) const {
    const double e1 = 2.0 * G * (1.0 + nu) / (1.0 - nu * nu);
    return rigid_partner ? e1 : 0.5 * e1;
  }
  void fill(PairCoefficients& c) const {
    c.kn = 4.0 / 3.0 * contact_modulus(c.rigid_partner) * std::sqrt(c.rbar);
  }
  template <class T>
  LIQ_INLINE static T force(const ContactState<T>& s) {
    return s.c.kn * s.overlap * lane_sqrt(s.overlap);
  }
  template <class T>
  LIQ_INLINE static T tangent_stiffness(const Coeff<T>& c, const T& d) {
    return 1.5 * c.kn * lane_sqrt(d);
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>& c, const T& d) {
    return 0.4 * c.kn * d * d * lane_sqrt(d);
  }
};

}  // namespace liq::dem
