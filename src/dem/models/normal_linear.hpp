#pragma once
// Linear normal spring, PFC linear model (DESIGN.md section 3; paper section 3.1):
//   Fn_spring = kn * d,   d = r_i + r_j - |x_j - x_i| > 0,
// kn given per contact (N/m, the paper's Table 4), or from a contact modulus E_c (Pa) as
//   kn = 2 * E_c * Rbar,  Rbar = r_i r_j/(r_i + r_j),
// so that stiffness scales with particle size and a size-scaled specimen keeps the soil's
// modulus. Strain energy 0.5*kn*d^2. The spring alone is never tensile (only d > 0 is seen).
// Limits: no stress dependence of stiffness (that is the Hertz-Mindlin law's job).
#include <vector>

#include "dem/contact_state.hpp"
#include "dem/models/law_params.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct LinearNormal {
  static constexpr Slot kSlot = Slot::normal;
  static constexpr const char* kName = "linear";
  static constexpr bool kConstantStiffness = true;
  static std::vector<ParamInfo> parameters() {
    return {{"kn", "N/m", 0.0, 1e15, 0.0, false, "normal stiffness per contact"},
            {"E_c", "Pa", 0.0, 1e15, 0.0, false, "contact modulus: kn = 2*E_c*Rbar"}};
  }
  explicit LinearNormal(const LawParams& p);
  LinearNormal(double kn_per_contact, double contact_modulus);

  double kn = 0;   // N/m, used when > 0
  double E_c = 0;  // Pa, used when kn == 0

  void fill(PairCoefficients& c) const { c.kn = kn > 0 ? kn : 2.0 * E_c * c.rbar; }
  template <class T>
  LIQ_INLINE static T force(const ContactState<T>& s) {
    return s.c.kn * s.overlap;
  }
  template <class T>
  LIQ_INLINE static T tangent_stiffness(const Coeff<T>& c, const T&) {
    return c.kn;
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>& c, const T& d) {
    return 0.5 * c.kn * d * d;
  }
};

}  // namespace liq::dem
