// The servo's integral action (src/lab/servo_integral.hpp) on a plant with a known answer: a
// quasi-static specimen of tangent stiffness K_t (dsigma = K_t deps) behind a wall servo whose
// proportional gain uses a boundary stiffness K = 100 K_t, as a cylinder's wall contacts are to
// a softened skeleton. The proportional servo alone has the time constant
// tau = K dt / (alpha K_t) and so trails a ramp of rate v by exactly v tau, and a creeping
// specimen (dsigma = K_t deps - R dt) by R tau; integral action must remove both, and follow a
// sine with the error of a second-order loop, of order (omega tau) (omega T_i), well below the
// proportional omega tau.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "lab/servo_integral.hpp"

namespace liq::test {
namespace {

constexpr double kKt = 1e7, kK = 1e9, kAlpha = 0.5, kDt = 1e-6, kT1 = 1e-3;
constexpr double kTau = kK * kDt / (kAlpha * kKt);  // 2e-4 s = T_1 / 5

// Runs `steps` steps towards target(t); creep R (Pa/s) relaxes the stress at a held strain.
// Returns the stress error target - sigma at each step.
std::vector<double> follow(const std::function<double(double)>& target, long steps, bool integral,
                           double creep = 0) {
  lab::ServoIntegral in(kKt, kAlpha, kDt, kT1);
  const double cap = 1e-2 / kDt;
  double sigma = target(0), h = 0.1;
  std::vector<double> err;
  for (long k = 0; k < steps; ++k) {
    const double t = double(k) * kDt;
    const double e = target(t) - sigma;
    err.push_back(e);
    const double r_p = std::clamp(kAlpha * e / (kK * kDt), -cap, cap);
    const double r = integral ? in.rate(r_p, cap, sigma, h, kK) : r_p;
    sigma += (kKt * r - creep) * kDt;
    h *= 1 - r * kDt;
  }
  return err;
}

double max_abs(const std::vector<double>& v, std::size_t from) {
  double m = 0;
  for (std::size_t k = from; k < v.size(); ++k) m = std::max(m, std::abs(v[k]));
  return m;
}

TEST(ServoIntegral, TimeConstantFollowsTheMeasuredStiffness) {
  lab::ServoIntegral in(kKt, kAlpha, kDt, kT1);
  EXPECT_DOUBLE_EQ(in.tangent_stiffness(), kKt);  // nothing measured yet: the modulus given
  EXPECT_DOUBLE_EQ(in.T_i(kK), 2 * kTau);         // 2 tau = 0.4 T_1 > T_1 / 4
  EXPECT_DOUBLE_EQ(in.T_i(kK / 10), 0.25 * kT1);  // never below T_1 / 4
}

TEST(ServoIntegral, RemovesTheLagOfARamp) {
  const double v = 1e6;  // Pa/s
  const auto ramp = [&](double t) { return 1e5 + v * t; };
  const long n = long(40 * kTau / kDt);
  const auto p = follow(ramp, n, false), pi = follow(ramp, n, true);
  std::printf("ramp: lag %.4g Pa proportional, %.4g Pa with the integral (v tau %.4g)\n", p.back(), pi.back(), v * kTau);
  // Proportional alone: the steady lag v tau (to 0.5%: the discrete loop's lag is v tau (1 -
  // alpha/2) / (1 - alpha/2) within O(dt / tau) = 0.5%).
  EXPECT_NEAR(p.back(), v * kTau, 5e-3 * v * kTau);
  // With the integral, 40 tau on (10 T_i): below 1% of it.
  EXPECT_LT(std::abs(pi.back()), 1e-2 * v * kTau);
}

TEST(ServoIntegral, RemovesTheLagOfACreepingSpecimen) {
  const double R = 1e6;  // Pa/s of stress lost at a held strain
  const auto held = [](double) { return 1e5; };
  const long n = long(300 * kTau / kDt);
  const auto p = follow(held, n, false, R), pi = follow(held, n, true, R);
  std::printf("creep: lag %.4g Pa proportional, %.4g Pa with the integral (R tau %.4g)\n", p.back(), pi.back(), R * kTau);
  EXPECT_NEAR(p.back(), R * kTau, 5e-3 * R * kTau);
  // The regression sees strain with no change of stress and holds K_t at its floor (K_t / 100),
  // so T_i is long (200 tau) and the error decays as exp(-t / T_i): 0.22 of the lag after
  // 300 tau. It must have halved by then and never exceed the proportional lag.
  EXPECT_LT(std::abs(pi.back()), 0.5 * R * kTau);
  EXPECT_LE(max_abs(pi, 0), 1.001 * R * kTau);
}

TEST(ServoIntegral, FollowsASineBetterThanTheProportionalServo) {
  const double A = 1e4, T = 20 * kT1, w = 2 * std::numbers::pi / T;  // T_sim = 20 T_1
  const auto sine = [&](double t) { return 1e5 + A * std::sin(w * t); };
  const long n = long(2 * T / kDt);
  const auto p = follow(sine, n, false), pi = follow(sine, n, true);
  const std::size_t second = std::size_t(n / 2);  // the second period, past the start-up
  const double wt = w * kTau;                       // 0.063
  std::printf("sine: max error %.4g Pa proportional, %.4g Pa with the integral (A omega tau %.4g)\n",
              max_abs(p, second), max_abs(pi, second), A * wt);
  EXPECT_NEAR(max_abs(p, second), A * wt / std::sqrt(1 + wt * wt), 0.02 * A * wt);
  // With T_i = 2 tau the error transfer is s^2 tau T_i / (s^2 tau T_i + s T_i + 1): at omega
  // its modulus is 0.79% of A (the proportional one 6.3%), to within the discrete loop's O(dt/tau).
  const double x = w * w * kTau * 2 * kTau, y = w * 2 * kTau;
  const double pi_amplitude = A * x / std::hypot(1 - x, y);
  EXPECT_NEAR(max_abs(pi, second), pi_amplitude, 0.02 * pi_amplitude);
}

}  // namespace
}  // namespace liq::test
