// Normal impact against the closed forms of the damped linear oscillator (DESIGN.md section 3):
//   full dashpot:  e = exp(-pi*beta/sqrt(1-beta^2)),  t_c = pi/(omega*sqrt(1-beta^2)),
//   no_tension:    the contact ends when kn*d + cn*d' = 0, at omega_d*t* =
//                  atan2(2*beta*sqrt(1-beta^2), 2*beta^2 - 1), and
//                  e = exp(-beta*omega*t*)*(beta/sqrt(1-beta^2)*sin(omega_d*t*) - cos(omega_d*t*)),
// omega = sqrt(kn/m*), for a sphere on a wall (m* = m) and on a like sphere (m* = m/2).
// Tolerance max(1%, 0.002) (issue 2). At omega*dt = 0.01 the undamped error is O((omega*dt)^2)
// (measured 1e-5); the explicit dashpot acts on the half-step velocity, a lag of
// beta*omega*dt/2 (0.35% at beta = 0.7, measured 0.45% on t*), so 1% separates a wrong law
// (a wrong beta or mode moves e by >10%) from the discretisation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;
constexpr double kPi = std::numbers::pi;
constexpr double kR = 1e-3, kRho = 2640, kKn = 1e6, kV0 = 0.1;

struct Expected {
  double e, tc;
};

Expected closed_form(double beta, double omega, bool no_tension) {
  const double s = std::sqrt(1 - beta * beta), wd = omega * s;
  if (!no_tension || beta == 0) return {std::exp(-kPi * beta / s), kPi / wd};
  const double phase = std::atan2(2 * beta * s, 2 * beta * beta - 1);  // omega_d * t*
  const double t = phase / wd;
  return {std::exp(-beta * omega * t) * (beta / s * std::sin(phase) - std::cos(phase)), t};
}

struct Measured {
  double e, tc;
};

// Runs one impact; `gap` and `separation_rate` read the contact from the particle states, so the
// measurement does not lean on the engine's own contact read-outs.
template <class Gap, class Rate>
Measured impact(dem::System& s, double dt, double cn, double v_approach, Gap gap, Rate rate,
                bool no_tension) {
  s.set_timestep({dt, 0.2});
  s.set_resort_interval(0);
  double d_prev = gap(), f_prev = kKn * d_prev - cn * rate();
  for (int k = 1; k < 200000; ++k) {
    s.step();
    const double d = gap();
    const double f = kKn * d - cn * rate();  // unclipped total normal force at t_k
    const bool ended = no_tension ? f <= 0 : d <= 0;
    if (ended) {
      const double frac = no_tension ? f_prev / (f_prev - f) : d_prev / (d_prev - d);
      const double t_end = (k - 1 + frac) * dt;
      // Free flight from here on (the last kick was the one at t_{k-1}): the separation rate
      // at the current half step is the rebound velocity.
      s.step();
      return {rate() / v_approach, t_end};
    }
    d_prev = d;
    f_prev = f;
  }
  ADD_FAILURE() << "contact never ended";
  return {0, 0};
}

void check(const char* what, double beta, bool no_tension, const Measured& m, const Expected& x) {
  std::printf("%-12s beta=%.1f %-10s e=%.5f (closed %.5f)  t_c*omega=%.5f (closed %.5f)\n", what,
              beta, no_tension ? "no_tension" : "full", m.e, x.e, m.tc, x.tc);
  EXPECT_NEAR(m.e, x.e, std::max(0.01 * x.e, 0.002)) << what << " beta " << beta;
  EXPECT_NEAR(m.tc, x.tc, 0.01 * x.tc) << what << " beta " << beta;
}

class NormalImpact : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(NormalImpact, SphereOnWall) {
  const auto [beta, no_tension] = GetParam();
  const auto model = linear_model({kKn, kKn, 0.5, beta, 0.0, no_tension ? "no_tension" : "full"});
  dem::System s(model, model);
  dem::Wall floor;
  floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
  s.add_wall(floor);
  s.add_particle(Vec3(0, 0, kR), kR, kRho, Vec3(0, 0, -kV0));
  const double m = sphere_mass(kR, kRho), omega = std::sqrt(kKn / m);
  const double cn = 2 * beta * std::sqrt(m * kKn);
  auto& p = s.particles();
  const auto got = impact(
      s, 0.01 / omega, cn, kV0, [&] { return kR - p.position(0).z(); },
      [&] { return p.velocity(0).z(); }, no_tension);
  const auto x = closed_form(beta, omega, no_tension);
  check("sphere-wall", beta, no_tension, {got.e, got.tc * omega}, {x.e, x.tc * omega});
}

TEST_P(NormalImpact, SphereOnSphere) {
  const auto [beta, no_tension] = GetParam();
  const auto model = linear_model({kKn, kKn, 0.5, beta, 0.0, no_tension ? "no_tension" : "full"});
  dem::System s(model, model);
  s.add_particle(Vec3(-kR, 0, 0), kR, kRho, Vec3(kV0, 0, 0));
  s.add_particle(Vec3(kR, 0, 0), kR, kRho, Vec3(-kV0, 0, 0));
  const double mstar = 0.5 * sphere_mass(kR, kRho), omega = std::sqrt(kKn / mstar);
  const double cn = 2 * beta * std::sqrt(mstar * kKn);
  auto& p = s.particles();
  auto left = [&] { return p.position(0).x() < p.position(1).x() ? 0 : 1; };
  const auto got = impact(
      s, 0.01 / omega, cn, 2 * kV0,
      [&] { return 2 * kR - std::abs(p.position(1).x() - p.position(0).x()); },
      [&] {
        const int a = left(), b = 1 - a;
        return p.velocity(b).x() - p.velocity(a).x();
      },
      no_tension);
  const auto x = closed_form(beta, omega, no_tension);
  check("sphere-sphere", beta, no_tension, {got.e, got.tc * omega}, {x.e, x.tc * omega});
}

INSTANTIATE_TEST_SUITE_P(BetaAndMode, NormalImpact,
                         ::testing::Combine(::testing::Values(0.0, 0.1, 0.3, 0.7),
                                            ::testing::Bool()));

// The published no_tension restitution values of DESIGN.md section 3, from the closed form.
TEST(NormalImpact, NoTensionClosedFormMatchesDesignValues) {
  EXPECT_NEAR(closed_form(0.1, 1.0, true).e, 0.744, 5e-4);
  EXPECT_NEAR(closed_form(0.3, 1.0, true).e, 0.451, 5e-4);
  EXPECT_NEAR(closed_form(0.7, 1.0, true).e, 0.210, 5e-4);
}

}  // namespace
}  // namespace liq::test
