#pragma once
// Rate-dependent Coulomb friction (the steady-state rate dependence of rate-and-state friction,
// Dieterich 1979, Ruina 1983; regularised at stick as in Rice & Ben-Zion 1996): the linear
// incremental shear spring of `coulomb` with the limit |Fs| <= mu(v) Fn_spring,
//   mu(v) = mu0 + a asinh(v / (2 v_ref)),   v = |vt| / clock rate  (the physical slip rate),
// which is mu0 + a ln(v / v_ref) for v >> v_ref and tends to mu0 at stick (continuous, no
// jump between static and sliding friction); clamped at 0 for large negative a ln(...).
// Physical meaning: a faster test slips its contacts faster; for quartz a is 0.005-0.015
// (velocity strengthening at room temperature, e.g. Dieterich 1981; Marone 1998): prior
// a in [-0.01, 0.02]. Limits: steady state only (no state variable, no healing with time of
// stick); v_ref sets where the logarithm begins. In quasi-static stages (clock rate 0) the
// limit is mu0. Reads the physical clock, so the loading frequency enters the replica's id.
// History: the shear force on j (3 values), odd under i <-> j.
#include <cmath>
#include <type_traits>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/contact_state.hpp"
#include "dem/lanes.hpp"
#include "dem/models/law_params.hpp"
#include "dem/models/tangent_plane.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct RateTangential {
  static constexpr Slot kSlot = Slot::tangential;
  static constexpr const char* kName = "rate_friction";
  static constexpr int history_size() { return 3; }
  static V3<double> shear_force(const double* h) { return {h[0], h[1], h[2]}; }  // history: Fs on j
  static constexpr bool kConstantStiffness = true;
  static constexpr bool kReadsPhysicalClock = true;
  static std::vector<ParamInfo> parameters() {
    ParamInfo ks{"ks", "N/m", 0.0, 1e15, 0.0, false, "shear stiffness per contact"};
    ParamInfo kappa{"kappa", "1", 0.0, 1e6, 0.0, false, "normal-to-shear stiffness ratio kn/ks"};
    ParamInfo mu{"mu", "1", 0.0, 100.0, 0.5, false, "friction at stick, mu0"};
    ParamInfo a{"a", "1", -1.0, 1.0, 0.0, false, "rate coefficient: d mu / d ln v"};
    ParamInfo v_ref{"v_ref", "m/s", 1e-12, 1.0, 1e-6, false, "slip rate where the logarithm begins"};
    a.prior_lo = -0.01, a.prior_hi = 0.02;
    return {ks, kappa, mu, a, v_ref};
  }
  explicit RateTangential(const LawParams& p);
  RateTangential(double ks_per_contact, double kn_over_ks, double mu0, double rate_a,
                 double slip_ref);

  double ks = 0, kappa = 0, mu = 0.5, a = 0, v_ref = 1e-6;

  void fill(PairCoefficients& c) const { c.ks = ks > 0 ? ks : c.kn / kappa; }
  template <class T>
  LIQ_INLINE static T tangent_stiffness(const Coeff<T>& c, const T&) {
    return c.ks;
  }
  // The friction coefficient at a physical slip rate v (m/s).
  template <class T>
  LIQ_INLINE T friction(const T& v) const {
    T m;
    if constexpr (std::is_same_v<T, double>) {
      m = mu + a * std::asinh(v / (2.0 * v_ref));
    } else {
      for (int q = 0; q < kPackWidth; ++q) m[q] = mu + a * std::asinh(v[q] / (2.0 * v_ref));
    }
    return m > splat<T>(0) ? m : splat<T>(0);
  }

  template <class T>
  LIQ_INLINE TangentialResult<T> compute(const ContactState<T>& s, T* h) const {
    const T zero = splat<T>(0), one = splat<T>(1);
    const Coeff<T>& c = s.c;
    const V3<T> fs = rotate_into_tangent_plane(V3<T>{h[0], h[1], h[2]}, s.n, s.twist);
    const V3<T> trial = fs - c.ks * s.dus;
    const T v = s.phys_rate > 0 ? lane_sqrt(dot(s.vt, s.vt)) * (1.0 / s.phys_rate) : zero;
    const T limit = friction(v) * s.fn_spring;
    const T f2 = dot(trial, trial);
    TangentialResult<T> out;
    out.sliding = f2 > limit * limit;
    out.fs = trial;
    out.slip = zero;
    if (any_lane(out.sliding)) {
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
  LIQ_INLINE static T energy(const Coeff<T>& c, const T&, const T* h) {
    return 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / c.ks;
  }
};

}  // namespace liq::dem
