#pragma once
// Rolling resistance, PFC rrlinear (Itasca PFC 6 "Rolling Resistance Linear Model"; Ai, Chen,
// Rotter & Ooi 2011, model A): an incremental elastic-plastic rolling spring
//   M_r <- R*M_r - k_r * dtheta_b,    |M_r| <= M* = mu_r * Rbar * Fn_spring,
//   k_r = k_s * Rbar^2,               Rbar = r_i r_j/(r_i + r_j) (r_i against a wall),
// dtheta_b the relative rotation of j against i this step in the tangent plane (bending, i.e.
// rolling; twisting is not resisted), R the carry into the new tangent plane (as the shear
// force's). At the limit the moment is scaled back and the work
// -(M_old + M_new)/2 . dtheta_slip, dtheta_slip = (M_new - M_trial)/k_r, is dissipated (its own
// ledger channel, `rolling_slip`). Stored energy 0.5 |M_r|^2 / k_r.
// Physical meaning: spheres roll too freely; the moment a flat or angular contact carries
// stands in for particle shape. mu_r is the lever arm as a fraction of Rbar; prior [0, 0.5]
// (DESIGN.md section 3). Limits: no viscous rolling dashpot
// (PFC's rr damping), no twisting resistance; the moment has no rate dependence.
// History: the rolling moment on j (3 values), odd under i <-> j.
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/contact_state.hpp"
#include "dem/lanes.hpp"
#include "dem/models/law_params.hpp"
#include "dem/models/tangent_plane.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct LinearRolling {
  static constexpr Slot kSlot = Slot::rolling;
  static constexpr const char* kName = "rrlinear";
  static constexpr int history_size() { return 3; }
  static constexpr bool kActive = true;
  static constexpr bool kNeedsConstantShear = true;  // kr = ks*Rbar^2
  static std::vector<ParamInfo> parameters() {
    ParamInfo mu_r{"mu_r", "1", 0.0, 100.0, 0.0, true,
                   "rolling friction: the moment limit is mu_r*Rbar*Fn"};
    mu_r.prior_lo = 0.0;
    mu_r.prior_hi = 0.5;
    return {mu_r};
  }
  explicit LinearRolling(const LawParams& p);
  explicit LinearRolling(double rolling_friction);

  double mu_r = 0;

  void fill(PairCoefficients& c) const { c.kr = c.ks * c.rbar * c.rbar; }

  template <class T>
  LIQ_INLINE RollingResult<T> compute(const ContactState<T>& s, T* h) const {
    const T zero = splat<T>(0), one = splat<T>(1);
    const Coeff<T>& c = s.c;
    const V3<T> m = rotate_into_tangent_plane(V3<T>{h[0], h[1], h[2]}, s.n, s.twist);
    const V3<T> bend = s.dtheta - dot(s.dtheta, s.n) * s.n;
    const V3<T> trial = m - c.kr * bend;
    const T limit = (mu_r * c.rbar) * s.fn_spring;
    const T m2 = dot(trial, trial);
    RollingResult<T> out;
    out.moment = trial;
    out.slip = zero;
    const auto rolling = m2 > limit * limit;
    if (any_lane(rolling)) {
      const T safe = rolling ? m2 : one;
      out.moment = (rolling ? limit / lane_sqrt(safe) : one) * trial;
      const T kr = c.kr > zero ? c.kr : one;
      const T work = -0.5 * dot(m + out.moment, out.moment - trial) / kr;
      out.slip = rolling ? work : zero;
    }
    h[0] = out.moment.x;
    h[1] = out.moment.y;
    h[2] = out.moment.z;
    return out;
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>& c, const T* h) {
    const T zero = splat<T>(0);
    const T kr = c.kr > zero ? c.kr : splat<T>(1);
    const T e = 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / kr;
    return c.kr > zero ? e : zero;
  }
};

}  // namespace liq::dem
