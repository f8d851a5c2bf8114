#pragma once
// Incremental linear shear spring with a Coulomb limit, PFC linear model (DESIGN.md section 3):
//   Fs <- R*Fs - ks*dus,    |Fs| <= mu * Fn_spring,
// R rotates the old force into the current tangent plane (the normal's change and the pair's
// common spin about it), dus is the tangential displacement of the contact points this step.
// When the trial force exceeds the limit it is scaled back; the slip displacement is then
// d_slip = (Fs_new - Fs_trial)/ks and the frictional work, as PFC books it,
// -(Fs_old + Fs_new)/2 . d_slip (zero without a force: mu = 0 dissipates nothing).
// ks per contact (N/m), or ks = kn/kappa (kappa = kn/ks, for the contact-modulus form).
// History: the shear force on particle j (3 values), odd under i <-> j.
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/lanes.hpp"
#include "dem/models/law_params.hpp"
#include "dem/models/tangent_plane.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct CoulombTangential {
  static constexpr Slot kSlot = Slot::tangential;
  static constexpr const char* kName = "coulomb";
  static constexpr bool kConstantStiffness = true;
  static constexpr int history_size() { return 3; }
  static V3<double> shear_force(const double* h) { return {h[0], h[1], h[2]}; }  // history: Fs on j
  static std::vector<ParamInfo> parameters() {
    return {{"ks", "N/m", 0.0, 1e15, 0.0, false, "shear stiffness per contact"},
            {"kappa", "1", 0.0, 1e6, 0.0, false, "normal-to-shear stiffness ratio kn/ks"},
            {"mu", "1", 0.0, 100.0, 0.5, false, "Coulomb friction coefficient"}};
  }
  explicit CoulombTangential(const LawParams& p);
  CoulombTangential(double ks_per_contact, double kn_over_ks, double friction);

  double ks = 0;     // N/m, used when > 0
  double kappa = 0;  // kn/ks, used when ks == 0
  double mu = 0.5;

  void fill(PairCoefficients& c) const { c.ks = ks > 0 ? ks : c.kn / kappa; }

  template <class T>
  LIQ_INLINE TangentialResult<T> compute(const ContactState<T>& s, T* h) const {
    const T zero = splat<T>(0), one = splat<T>(1);
    const Coeff<T>& c = s.c;
    const V3<T> fs = rotate_into_tangent_plane(V3<T>{h[0], h[1], h[2]}, s.n, s.twist);
    const V3<T> trial = fs - c.ks * s.dus;
    const T limit = mu * s.fn_spring;
    const T f2 = dot(trial, trial);
    TangentialResult<T> out;
    out.sliding = f2 > limit * limit;
    out.fs = trial;
    out.slip = zero;
    if (any_lane(out.sliding)) {  // rare in a quasi-static packing: skip the divisions
      const T safe = out.sliding ? f2 : one;
      out.fs = (out.sliding ? limit / lane_sqrt(safe) : one) * trial;
      const T work = -0.5 * dot(fs + out.fs, out.fs - trial) / c.ks;
      out.slip = out.sliding ? work : zero;
    }
    h[0] = out.fs.x;
    h[1] = out.fs.y;
    h[2] = out.fs.z;
    return out;
  }
  template <class T>
  LIQ_INLINE static T tangent_stiffness(const Coeff<T>& c, const T&) {
    return c.ks;
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>& c, const T&, const T* h) {
    return 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / c.ks;
  }
};

}  // namespace liq::dem
