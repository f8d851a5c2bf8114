#pragma once
// Mindlin tangential spring with a Coulomb limit, the "no-slip" Hertz-Mindlin form (Mindlin
// 1949; Di Renzo & Di Maio 2004; PFC "hertz", LIGGGHTS "tangential history"; Chung & Ooi
// 2011):
//   Fs <- R*Fs - k_t*dus,   k_t = 8 G* a,   a = sqrt(R* d),   |Fs| <= mu * Fn_spring,
//   1/G* = (2 - nu)/G per sphere (twice that for two like spheres; once against a rigid wall).
// R carries the force into the new tangent plane (as coulomb). When the normal load falls
// (k_t below the last step's), the force is first scaled by k_t/k_t,old (LAMMPS GRANULAR's
// mindlin_rescale), so an unloading contact never gives back more than it stored (the known
// energy defect of incremental Mindlin springs; Thornton et al. 2013). The law books, besides
// the Coulomb cap's work, the difference between the work done on the spring,
// -(Fs_old + Fs_new)/2 . dus, and the change of 0.5 |Fs|^2 / k_t as its dissipation (the
// tangential ledger channel, `slip`): with the rescale it is >= 0 on loading and unloading.
// Physical meaning: the shear stiffness of a contact grows with its normal force as the normal
// one does. Limits: no Mindlin-Deresiewicz micro-slip annulus (the unloading correction).
// The pair constant ks holds 8 G* sqrt(R*) (N/m^1.5), not a stiffness.
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/contact_state.hpp"
#include "dem/lanes.hpp"
#include "dem/models/law_params.hpp"
#include "dem/models/tangent_plane.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct MindlinTangential {
  static constexpr Slot kSlot = Slot::tangential;
  static constexpr const char* kName = "mindlin";
  static constexpr bool kReadsPreviousOverlap = true;
  static constexpr int history_size() { return 3; }
  static V3<double> shear_force(const double* h) { return {h[0], h[1], h[2]}; }  // history: Fs on j
  static std::vector<ParamInfo> parameters() {
    ParamInfo G{"G", "Pa", 1e3, 1e13, 0.0, true, "particle shear modulus (as the hertz law's)"};
    ParamInfo nu{"nu", "1", 0.0, 0.499, 0.25, false, "particle Poisson's ratio"};
    ParamInfo mu{"mu", "1", 0.0, 100.0, 0.5, false, "Coulomb friction coefficient"};
    G.prior_lo = 1e8, G.prior_hi = 3e10;
    nu.prior_lo = 0.1, nu.prior_hi = 0.3;
    mu.prior_lo = 0.2, mu.prior_hi = 0.7;
    return {G, nu, mu};
  }
  explicit MindlinTangential(const LawParams& p);
  MindlinTangential(double shear_modulus, double poisson, double friction);

  double G = 0, nu = 0.25, mu = 0.5;

  double shear_modulus_of_pair(bool rigid_partner) const {
    const double g1 = G / (2.0 - nu);
    return rigid_partner ? g1 : 0.5 * g1;
  }
  void fill(PairCoefficients& c) const {
    c.ks = 8.0 * shear_modulus_of_pair(c.rigid_partner) * std::sqrt(c.rbar);
  }
  template <class T>
  LIQ_INLINE static T tangent_stiffness(const Coeff<T>& c, const T& d) {
    return c.ks * lane_sqrt(d);
  }

  template <class T>
  LIQ_INLINE TangentialResult<T> compute(const ContactState<T>& s, T* h) const {
    const T zero = splat<T>(0), one = splat<T>(1);
    const V3<T> old{h[0], h[1], h[2]};
    const T kt = s.ks_tangent;
    const T kt_old = s.c.ks * lane_sqrt(s.overlap_prev);
    V3<T> fs = rotate_into_tangent_plane(old, s.n, s.twist);
    const auto unloading = kt < kt_old;
    if (any_lane(unloading)) fs = (unloading ? kt / (kt_old > zero ? kt_old : one) : one) * fs;
    const V3<T> trial = fs - kt * s.dus;
    const T limit = mu * s.fn_spring;
    const T f2 = dot(trial, trial);
    TangentialResult<T> out;
    out.sliding = f2 > limit * limit;
    out.fs = trial;
    if (any_lane(out.sliding)) {
      const T safe = out.sliding ? f2 : one;
      out.fs = (out.sliding ? limit / lane_sqrt(safe) : one) * trial;
    }
    // Dissipation = work on the spring - change of its energy (zero for a constant k_t that
    // does not slide; the Coulomb cap's work when it slides).
    const T work = -0.5 * dot(fs + out.fs, s.dus);
    const T e_new = 0.5 * dot(out.fs, out.fs) / (kt > zero ? kt : one);
    const T e_old = 0.5 * dot(old, old) / (kt_old > zero ? kt_old : one);
    out.slip = work - (e_new - e_old);
    h[0] = out.fs.x;
    h[1] = out.fs.y;
    h[2] = out.fs.z;
    return out;
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>& c, const T& d, const T* h) {
    const T kt = c.ks * lane_sqrt(d);
    const T zero = splat<T>(0);
    const T e = 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / (kt > zero ? kt : splat<T>(1));
    return kt > zero ? e : zero;
  }
};

}  // namespace liq::dem
