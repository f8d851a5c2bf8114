#pragma once
// Normal and shear viscous dashpots, PFC linear model (DESIGN.md section 3):
//   Fn_d = -cn*vn,  cn = 2*beta_n*sqrt(m* kn);   Fs_d = -cs*vt,  cs = 2*beta_s*sqrt(m* ks),
// vn, vt the normal and tangential relative velocity of the contact points (j relative to i).
// Normal modes: `full` (PFC default) lets the dashpot pull, e = exp(-pi*beta/sqrt(1-beta^2));
// `no_tension` clips the total normal force at zero, so the contact carries no force once the
// total vanishes (closed form in DESIGN.md section 3). The shear dashpot is off while sliding.
// With a stiffness that grows with overlap (Hertz-Mindlin) the coefficients follow the tangent
// stiffness, c = 2*beta*sqrt(m* k_tangent), so beta stays the critical damping ratio.
#include <cmath>
#include <vector>

#include "dem/lanes.hpp"
#include "dem/contact_state.hpp"
#include "dem/models/law_params.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct ViscousDamping {
  static constexpr Slot kSlot = Slot::damping;
  static constexpr const char* kName = "viscous";
  enum class Mode { full, no_tension };
  static std::vector<ParamInfo> parameters() {
    return {{"beta_n", "1", 0.0, 0.999, 0.0, false, "normal critical damping ratio"},
            {"beta_s", "1", 0.0, 0.999, 0.0, false, "shear critical damping ratio"}};
  }
  static std::vector<OptionInfo> options() {
    return {{"mode", {"full", "no_tension"}, "normal dashpot mode"}};
  }
  explicit ViscousDamping(const LawParams& p);
  ViscousDamping(double beta_normal, double beta_shear, Mode m);

  double beta_n = 0;
  double beta_s = 0;
  Mode mode = Mode::full;

  bool normal_dashpot() const { return beta_n > 0; }
  bool shear_dashpot() const { return beta_s > 0; }
  void fill(PairCoefficients& c) const {
    c.cn = 2.0 * beta_n * std::sqrt(c.mstar * c.kn);
    c.cs = 2.0 * beta_s * std::sqrt(c.mstar * c.ks);
  }
  template <class T>
  LIQ_INLINE static T normal(const ContactState<T>& s) {
    return -(s.c.cn * s.dash_n_scale) * s.vn;
  }
  template <class T>
  LIQ_INLINE static V3<T> shear(const ContactState<T>& s) {
    return -(s.c.cs * s.dash_s_scale) * s.vt;
  }
  // Total normal force after the mode's clip.
  template <class T>
  LIQ_INLINE T clip(const T& fn_total) const {
    if (mode == Mode::full) return fn_total;
    const T zero = splat<T>(0);
    return fn_total < zero ? zero : fn_total;
  }
};

}  // namespace liq::dem
