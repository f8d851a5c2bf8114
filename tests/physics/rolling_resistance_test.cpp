// Rolling resistance, PFC rrlinear (models/rolling_linear.hpp), against closed forms:
//  - the law, driven through a triangle wave of bending rotation +-theta0 at a fixed normal
//    force: the moment saturates at M* = mu_r*Rbar*Fn, its elastic slope is kr = ks*Rbar^2, a
//    twist about the normal is not resisted, and the hysteresis loop of the elastic-perfectly
//    plastic spring has the area 4*M*(theta0 - M*/kr); the dissipation the law books over a
//    cycle equals the loop's area (per step the trapezoid work is the stored energy change plus
//    the booked work exactly, so only round-off separates them);
//  - a sphere rolling on a plane under gravity (Ai, Chen, Rotter & Ooi 2011, Powder Technol.
//    206, model A): rolling without slip, m dv/dt = F, I dw/dt = -r F - M*, v = r w, so
//    dv/dt = -5 mu_r g / 7 and it stops after s = 7 v0^2 / (10 mu_r g).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/models/gravity.hpp"
#include "dem/models/rolling_linear.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::V3;
using dem::Vec3;

TEST(RollingResistance, TorqueLimitAndHysteresisLoop) {
  const double mu_r = 0.2, ks = 2e6, ri = 1e-3, rj = 2e-3, fn = 3.0;
  const dem::LinearRolling law(mu_r);
  dem::PairCoefficients pc;
  pc.rbar = ri * rj / (ri + rj);
  pc.ks = ks;
  law.fill(pc);
  const double kr = ks * pc.rbar * pc.rbar, mstar = mu_r * pc.rbar * fn;
  EXPECT_DOUBLE_EQ(pc.kr, kr);

  dem::ContactState<double> s{};
  s.c = dem::coeff_of(pc);
  s.n = {0, 0, 1};
  s.fn_spring = fn;
  s.overlap = 1e-6;
  double h[3] = {0, 0, 0};

  // A twist about the normal alone: no moment.
  s.dtheta = {0, 0, 1e-3};
  law.compute(s, h);
  EXPECT_EQ(h[0], 0.0);
  EXPECT_EQ(h[1], 0.0);
  EXPECT_EQ(h[2], 0.0);

  // First loading: elastic slope -kr (the moment on j opposes j's rotation).
  const double theta0 = 3.0 * mstar / kr;
  const int quarter = 1000;
  const double step = theta0 / quarter;
  s.dtheta = {step, 0, 0};
  const auto first = law.compute(s, h);
  EXPECT_NEAR(first.moment.x, -kr * step, 1e-12 * kr * step);
  EXPECT_EQ(first.slip, 0.0);

  // Cycles of +-theta0 (the first quarter already begun): record -M against theta.
  double theta = step, m_prev = -first.moment.x, peak = 0, area = 0, booked = 0;
  int cycle_steps = 0;
  for (int k = 1; k < 9 * quarter; ++k) {
    const int phase = (k / quarter) % 4;  // up, down, down, up
    const double d = (phase == 0 || phase == 3) ? step : -step;
    s.dtheta = {d, 0, 0};
    const auto r = law.compute(s, h);
    const double m = -r.moment.x;
    theta += d;
    peak = std::max(peak, std::sqrt(dot(r.moment, r.moment)));
    if (k >= quarter && k < 5 * quarter) {  // one whole cycle, theta0 back to theta0
      area += 0.5 * (m + m_prev) * d;
      booked += r.slip;
      ++cycle_steps;
    }
    m_prev = m;
  }
  const double closed = 4.0 * mstar * (theta0 - mstar / kr);
  std::printf("M* %.6g N m, peak %.6g; loop area %.8g J, closed form %.8g J, booked %.8g J\n",
              mstar, peak, area, closed, booked);
  EXPECT_EQ(cycle_steps, 4 * quarter);
  EXPECT_NEAR(peak, mstar, 1e-12 * mstar);
  // Trapezoid rule on 4000 steps: exact on the straight parts, off by at most M*dtheta/4 at each
  // of the 4 yield points per cycle, i.e. < 4e-4 of the area here.
  EXPECT_NEAR(area, closed, 1e-3 * closed);
  EXPECT_NEAR(booked, area, 1e-9 * area);
}

TEST(RollingResistance, SphereRollingOnAPlaneStopsAtTheClosedForm) {
  const double r = 2.5e-3, rho = 2650, kn = 1e5, mu = 0.5, mu_r = 0.1, g = 9.81, v0 = 0.05;
  const double m = sphere_mass(r, rho);
  // A normal dashpot settles the normal bounce; friction holds the contact point (rolling
  // without slip needs |F|/Fn = 5 mu_r/7 = 0.07 < mu).
  const auto model = linear_model({kn, kn, mu, 0.3, 0.0, "full", mu_r});
  dem::System s(model, model);
  dem::Wall floor;
  floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
  s.add_wall(floor);
  s.add_particle(Vec3(0, 0, r - m * g / kn), r, rho, Vec3(v0, 0, 0), Vec3(0, v0 / r, 0));
  s.add_effect(std::make_unique<dem::Gravity>(Vec3(0, 0, -g)));
  s.set_timestep({0.05 * std::sqrt(m / kn), 0.2});
  s.step();
  s.reset_ledger();  // from a whole step, so that the kinetic energy is defined
  const double expected = 7.0 * v0 * v0 / (10.0 * mu_r * g);
  double x_stop = -1, t = 0, slip_velocity = 0;
  for (long k = 0; k < 2000000 && x_stop < 0; ++k) {
    s.step();
    t += s.dt();
    const auto& p = s.particles();
    slip_velocity = std::max(slip_velocity, std::abs(p.velocity(0).x() - r * p.spin(0).y()));
    if (p.velocity(0).x() <= 0) x_stop = p.position(0).x();
  }
  const auto l = s.ledger();
  std::printf("stopped at x = %.6g m after %.4g s; closed form %.6g m (%.4g s); largest slip "
              "velocity %.2g m/s; ledger: rolling_slip %.4g J, slip %.3g J, error %.2e of KE0\n",
              x_stop, t, expected, v0 / (5.0 * mu_r * g / 7.0), slip_velocity, l.rolling_slip,
              l.slip, std::abs(l.balance_error()) / l.kinetic0);
  ASSERT_GT(x_stop, 0);
  // The springs' elastic travel (M*/kr * r ~ 2e-9 m, F/ks ~ 1e-8 m) and the step (v0*dt ~ 1e-7
  // m) are all below 1e-4 of s: 0.5% leaves room only for a wrong law, not for a wrong
  // integration.
  EXPECT_NEAR(x_stop, expected, 0.005 * expected);
  // It rolled, not slid: the contact point moves only by the shear spring's settling at the
  // start (~1e-3 v0); sliding would move it at a fair fraction of v0.
  EXPECT_LT(slip_velocity, 1e-2 * v0);
  // The kinetic energy went into rolling friction (gravity does no work on a level roll).
  EXPECT_NEAR(l.rolling_slip, l.kinetic0 - l.kinetic, 0.005 * l.kinetic0);
  EXPECT_LT(std::abs(l.balance_error()), 0.005 * l.kinetic0);
}

}  // namespace
}  // namespace liq::test
