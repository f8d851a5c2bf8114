// Rate-dependent friction (models/tangential_rate.hpp): mu(v) = mu0 + a asinh(v / (2 v_ref)) on
// the physical slip rate v = |vt| / clock rate.
//  - The same simulated sliding under two clock rates (physical slip rates 1e-4 and 1e-2 m/s)
//    gives sliding forces whose friction coefficients differ by a ln(v2/v1) (the steady-state
//    rate-and-state law; asinh(x/2) = ln x + O(x^-2), 1e-4 here): the physical rate enters
//    through the clock, not the simulated velocity.
//  - At stick the limit is continuous: the sliding force at a vanishing slip rate tends to
//    mu0 Fn, and the quasi-static clock (rate 0) gives exactly mu0 Fn.
//  - The engine passes its clock to the law: a sphere sliding on a plane decelerates at
//    mu(v/rate) g in its first steps, for two clock rates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/models/gravity.hpp"
#include "dem/models/tangential_rate.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

// Slides a contact at simulated speed v_sim under the clock rate until the force saturates;
// returns |Fs| / Fn.
double sliding_friction(const dem::RateTangential& law, double v_sim, double clock_rate) {
  dem::PairCoefficients pc;
  pc.ks = 1e6;
  dem::ContactState<double> s{};
  s.c = dem::coeff_of(pc);
  s.n = {0, 0, 1};
  s.fn_spring = 2.0;
  s.overlap = 1e-6;
  s.dt = 1e-6;
  s.phys_rate = clock_rate;
  s.vt = {v_sim, 0, 0};
  s.dus = {v_sim * s.dt, 0, 0};
  double h[3] = {0, 0, 0};
  dem::TangentialResult<double> r{};
  for (int k = 0; k < 100000 && !r.sliding; ++k) r = law.compute(s, h);
  EXPECT_TRUE(r.sliding);
  r = law.compute(s, h);  // one step more, fully sliding
  return std::sqrt(dot(r.fs, r.fs)) / s.fn_spring;
}

TEST(RateFriction, SlidingForceAtTwoPhysicalSlipRates) {
  const double mu0 = 0.5, a = 0.01, v_ref = 1e-6, v_sim = 0.1;
  const dem::RateTangential law(1e6, 0.0, mu0, a, v_ref);
  const double mu1 = sliding_friction(law, v_sim, v_sim / 1e-4);  // physical 1e-4 m/s
  const double mu2 = sliding_friction(law, v_sim, v_sim / 1e-2);  // physical 1e-2 m/s
  std::printf("mu at 1e-4 m/s %.8f, at 1e-2 m/s %.8f; difference %.3e, a ln 100 = %.3e\n", mu1,
              mu2, mu2 - mu1, a * std::log(100.0));
  EXPECT_NEAR(mu2 - mu1, a * std::log(100.0), 1e-6);
  EXPECT_NEAR(mu1, mu0 + a * std::log(1e-4 / v_ref), 1e-6);
  // Velocity weakening too (a < 0 inside the prior).
  const dem::RateTangential weak(1e6, 0.0, mu0, -0.01, v_ref);
  EXPECT_NEAR(sliding_friction(weak, v_sim, v_sim / 1e-2) - sliding_friction(weak, v_sim, v_sim / 1e-4),
              -0.01 * std::log(100.0), 1e-6);
}

TEST(RateFriction, ContinuousAtStick) {
  const double mu0 = 0.5, a = 0.02, v_ref = 1e-6;
  const dem::RateTangential law(1e6, 0.0, mu0, a, v_ref);
  double prev = 1e9;
  for (double v : {1e-6, 1e-8, 1e-10, 1e-12}) {
    const double m = sliding_friction(law, 0.1, 0.1 / v);
    std::printf("v %.0e m/s: mu %.10f\n", v, m);
    EXPECT_LT(m, prev);  // decreasing towards stick
    prev = m;
  }
  EXPECT_NEAR(prev, mu0, a * 1e-6);                       // a asinh(5e-7) = 1e-8
  EXPECT_NEAR(sliding_friction(law, 0.1, 0.0), mu0, 1e-12);  // quasi-static clock
}

TEST(RateFriction, TheEngineClockReachesTheLaw) {
  // A non-rotating start: the sphere slides; friction decelerates its centre at mu g.
  const double r = 2e-3, rho = 2650, kn = 1e5, g = 9.81, v0 = 0.5, mu0 = 0.4, a = 0.02;
  const double m = sphere_mass(r, rho);
  dem::ContactModelSpec spec;
  spec.normal.params.values["kn"] = kn;
  spec.tangential.name = "rate_friction";
  spec.tangential.params.values = {{"ks", kn}, {"mu", mu0}, {"a", a}};
  spec.damping.params.values = {{"beta_n", 0.3}};
  const auto model = dem::make_contact_model(spec);
  auto decel = [&](double clock_rate) {
    dem::System s(model, model);
    dem::Wall floor;
    floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
    s.add_wall(floor);
    s.add_particle(Vec3(0, 0, r - m * g / kn), r, rho, Vec3(v0, 0, 0));
    s.add_effect(std::make_unique<dem::Gravity>(Vec3(0, 0, -g)));
    s.set_timestep({0.02 * std::sqrt(m / kn), 0.2});
    s.set_physical_clock({0.0, clock_rate});
    for (int k = 0; k < 400; ++k) s.step();  // the shear spring saturates: sliding
    const double v1 = s.particles().velocity(0).x();
    const long n = 200;
    for (long k = 0; k < n; ++k) s.step();
    return (v1 - s.particles().velocity(0).x()) / (n * s.dt()) / g;  // = mu while sliding
  };
  // Slip speed ~v0: it falls at 3.5 mu g (the spin builds up), 1.5% over the 600 steps, so the
  // physical slip rates stay ~5e-5 and ~5e-3 m/s; a ln(0.985) = 3e-4 is the budget's bulk.
  const double slow = decel(v0 / 5e-5), fast = decel(v0 / 5e-3);
  std::printf("deceleration / g: clock for 5e-5 m/s %.6f, for 5e-3 m/s %.6f (a ln 100 = %.4f)\n",
              slow, fast, a * std::log(100.0));
  EXPECT_NEAR(fast - slow, a * std::log(100.0), 1e-3);
  EXPECT_NEAR(slow, mu0 + a * std::log(5e-5 / 1e-6), 1e-3);
}

}  // namespace
}  // namespace liq::test
