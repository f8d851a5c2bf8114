// Drainage laws (src/lab/drainage_*.cpp) against the closed forms of a linear skeleton, on the
// quick specimen under a small two-way deviator (q_a = 0.5 kPa, 0.5% of sigma'_3c, so the
// skeleton stays near its elastic limit) at 1 Hz:
//  - undrained: u/q = beta (measured; 1/3 for an isotropic skeleton, beta = 1/3 + K/J with the
//    q-volume coupling J of an anisotropic one);
//  - partial drainage with conductivity k, i.e. dV/dt = -V kappa u, kappa = pi^2 k/(gamma_w H^2):
//    u/q = beta i w tau / (1 + i w tau), tau = 1/(K kappa), in amplitude and phase at
//    w tau = 0.1, 1 and 10; K, the skeleton's drained bulk modulus, is measured on the same
//    specimen nearly drained (w tau = 0.01: there eps_v/q = beta/K to 1e-4);
//  - compressible fluid K_f: u/q = beta B, B = 1 / (1 + n K / K_f) (Skempton), at B ~ 0.8.
// Each run fits u and q over cycles 3-6 to sin, cos, a constant and a drift (the loose
// specimen's slow pore-pressure build-up), then compares the complex ratio u/q. Tolerance:
// 0.01 of beta in amplitude and 0.02 rad in phase. At w tau = 10 the start-up transient
// (amplitude ~0.1 beta, decaying with tau) is exp(-3 * 2 pi / 10) = 0.15 of that, 0.015 beta, at
// cycle 3 and 0.003 beta at cycle 6; a decaying term projects onto the fitted sine and cosine
// far less than its size (measured: the three cases and the compressible one agree with the
// closed forms to 1e-4 of beta and 1e-3 rad, printed beside each check), so 0.01 beta holds a
// margin for the skeleton's nonlinearity at other seeds. The fluid's energy closes:
// its work equals what drainage dissipated (partial, to 1%), or exceeds what it stores by the
// jitter of a boundary that follows the DEM's stress noise one step late (compressible).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

struct Response {
  cd u_over_q;   // phasor ratio at the loading frequency
  cd ev_over_q;  // volumetric strain per Pa
  double porosity_hint = 0;
  lab::ReplicaResult res;
};

// Least squares of y on [sin wt, cos wt, 1, t] over the records with cycle in [3, 6]; returns
// the phasor a + ... such that y ~ Im(P e^{iwt}) = Re(P) sin + Im(P) cos.
cd phasor(const std::vector<lab::StateRecord>& s, double f, double (*get)(const lab::StateRecord&)) {
  double A[4][4] = {}, b[4] = {};
  for (const auto& r : s) {
    if (r.cycle < 3.0) continue;
    const double w = 2 * kPi * f * r.time;
    const double x[4] = {std::sin(w), std::cos(w), 1.0, r.time};
    for (int i = 0; i < 4; ++i) {
      b[i] += x[i] * get(r);
      for (int j = 0; j < 4; ++j) A[i][j] += x[i] * x[j];
    }
  }
  for (int i = 0; i < 4; ++i)  // Gauss-Jordan, the system is small and well conditioned
    for (int k = 0; k < 4; ++k) {
      if (k == i) continue;
      const double m = A[k][i] / A[i][i];
      for (int j = 0; j < 4; ++j) A[k][j] -= m * A[i][j];
      b[k] -= m * b[i];
    }
  return {b[0] / A[0][0], b[1] / A[1][1]};
}

Response run(std::vector<std::string> drainage) {
  std::vector<std::string> o = {"loading.amplitude=500.0", "loading.cycles=6",
                                "output.interval=0.01"};
  o.insert(o.end(), drainage.begin(), drainage.end());
  Response out;
  out.res = run_quiet(quick_spec(o));
  EXPECT_EQ(out.res.status, "ok") << out.res.reason;
  const auto& s = out.res.series;
  const cd q = phasor(s, 1.0, [](const lab::StateRecord& r) { return r.q; });
  out.u_over_q = phasor(s, 1.0, [](const lab::StateRecord& r) { return r.du; }) / q;
  out.ev_over_q = phasor(s, 1.0, [](const lab::StateRecord& r) { return r.eps_v; }) / q;
  return out;
}

std::string set_partial(double k) {
  char b[64];
  std::snprintf(b, sizeof b, "drainage.permeability=%.6g", k);
  return b;
}

TEST(Drainage, PartialAndCompressibleAgainstTheLinearSkeleton) {
  const double H = 0.14, gamma_w = 9810, w = 2 * kPi * 1.0;
  const Response undrained = run({});
  const double beta = std::abs(undrained.u_over_q);
  std::printf("undrained: u/q = %.4f (phase %.3f rad), fluid work %.3g J\n", beta,
              std::arg(undrained.u_over_q), undrained.res.fluid_work);
  EXPECT_GT(beta, 0.2);
  EXPECT_LT(beta, 0.5);
  // The volume is held to round-off (~1e-16 of V per step, 2e5 steps): against u_max V (q_a
  // times the cell's ~1e-5 m3) that is < 1e-10.
  EXPECT_LT(std::abs(undrained.res.fluid_work), 1e-10 * 500.0 * 1e-5);

  // The conductivity for a w tau at a skeleton modulus K: first nearly drained (w tau 0.01) at a
  // guess of K (a third of the undrained axial modulus: an isotropic skeleton with nu ~ 0.2),
  // which measures K; then the three cases at the measured K.
  auto k_for = [&](double wt, double K) { return w / (wt * K) * gamma_w * H * H / (kPi * kPi); };
  const double K_guess = undrained.res.modulus / 3.0;
  const Response drained = run({"drainage.law=partial", set_partial(k_for(0.01, K_guess))});
  const double K = beta / std::abs(drained.ev_over_q);
  std::printf("nearly drained: eps_v/q = %.4g 1/Pa -> K = %.4g Pa (guess %.4g)\n",
              std::abs(drained.ev_over_q), K, K_guess);

  for (double wt_target : {0.1, 1.0, 10.0}) {
    const double k = k_for(wt_target, K);
    const Response r = run({"drainage.law=partial", set_partial(k)});
    const double kappa = kPi * kPi * k / (gamma_w * H * H), wt = w / (K * kappa);
    const cd expected = beta * cd(0, wt) / cd(1, wt);
    std::printf("partial k %.3g m/s, w tau %.3g: |u/q| %.4f (closed form %.4f), phase %.3f rad "
                "(%.3f); fluid work %.4g J, drained %.4g J\n",
                k, wt, std::abs(r.u_over_q), std::abs(expected), std::arg(r.u_over_q),
                std::arg(expected), r.res.fluid_work, r.res.fluid_drained);
    EXPECT_NEAR(std::abs(r.u_over_q), std::abs(expected), 0.01 * beta) << "w tau " << wt;
    EXPECT_NEAR(std::arg(r.u_over_q), std::arg(expected), 0.02) << "w tau " << wt;
    EXPECT_NEAR(r.res.fluid_work, r.res.fluid_drained, 0.01 * r.res.fluid_drained);
  }

  // Compressible: K_f for B = 0.8 at the measured K and the porosity the law uses.
  const double n = undrained.res.porosity0, B = 0.8, K_f = n * K / (1.0 / B - 1.0);
  char set[64];
  std::snprintf(set, sizeof set, "drainage.K_f=%.6g", K_f);
  const Response c = run({"drainage.law=compressible", set});
  std::printf("compressible K_f %.4g Pa (n %.3f): u/q %.4f (closed form beta B = %.4f), phase "
              "%.3f rad; fluid work %.4g J, stored %.4g J\n",
              K_f, n, std::abs(c.u_over_q), beta * B, std::arg(c.u_over_q), c.res.fluid_work,
              c.res.fluid_stored);
  EXPECT_NEAR(std::abs(c.u_over_q), beta * B, 0.01 * beta);
  EXPECT_NEAR(std::arg(c.u_over_q), 0.0, 0.02);
  // The boundary follows u with one step's lag, and u carries the DEM's step-to-step stress
  // noise: the fluid takes that jitter's work on top of what it stores, never less.
  EXPECT_GE(c.res.fluid_work, c.res.fluid_stored);
  EXPECT_GT(c.res.fluid_stored, 0.0);
}

}  // namespace
}  // namespace liq::test
