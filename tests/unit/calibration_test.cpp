// The fitting and refusal logic of `liq calibrate` (issue 14, item 4, acceptance 3) on analytic
// forward models: a linear one, whose estimate and covariance are known in closed form and whose
// 95% intervals must cover the truth 95% of the time (shown by simulation); a nonlinear one
// shaped like the CU targets' dependence on stiffness and rolling friction; and the ill-posed
// requests the rule must refuse, naming the parameter.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "loop/calibration.hpp"

namespace liq::loop {
namespace {

// pred = A p: two targets, two parameters in [0, 1].
const Eigen::Matrix2d kA = (Eigen::Matrix2d() << 2.0, 1.0, 0.5, 3.0).finished();

Prediction linear(const std::vector<double>& p) {
  const Eigen::Vector2d y = kA * Eigen::Vector2d(p[0], p[1]);
  return {{y(0), y(1)}, {0.0, 0.0}};
}

std::vector<FreeParameter> unit_priors() { return {{"a", 0.0, 1.0, 0.5}, {"b", 0.0, 1.0, 0.5}}; }

TEST(Calibration, LinearModelRecoversTheTruthWithItsClosedFormCovariance) {
  const Eigen::Vector2d truth(0.3, 0.7), sigma(0.01, 0.02);
  const Eigen::Vector2d y = kA * truth;
  const CalibrationResult r = calibrate(unit_priors(), {{"y1", y(0), sigma(0)}, {"y2", y(1), sigma(1)}}, linear);
  ASSERT_FALSE(r.refused) << r.reason;
  EXPECT_NEAR(r.value[0], 0.3, 1e-6);
  EXPECT_NEAR(r.value[1], 0.7, 1e-6);
  EXPECT_LT(r.chi2_after, 1e-8);
  // Cov = (A^T W A)^-1, W = diag(1/sigma^2); central differences are exact on a linear model.
  const Eigen::Matrix2d W = sigma.cwiseInverse().cwiseAbs2().asDiagonal();
  const Eigen::Matrix2d C = (kA.transpose() * W * kA).inverse();
  EXPECT_NEAR(r.sd[0], std::sqrt(C(0, 0)), 1e-9);
  EXPECT_NEAR(r.sd[1], std::sqrt(C(1, 1)), 1e-9);
  EXPECT_NEAR(r.hi95[0] - r.lo95[0], 2 * 1.959964 * std::sqrt(C(0, 0)), 1e-9);
  // The first trials: the start, then its Jacobian's stencil, +-5% of a's and b's prior width.
  ASSERT_GE(r.trials.size(), 5u);
  EXPECT_DOUBLE_EQ(r.trials[1].parameters[0], 0.45);
  EXPECT_DOUBLE_EQ(r.trials[2].parameters[0], 0.55);
  EXPECT_DOUBLE_EQ(r.trials[3].parameters[1], 0.45);
  EXPECT_DOUBLE_EQ(r.trials[4].parameters[1], 0.55);
}

// E and q of a CU test against contact stiffness k and rolling friction mu_r, in the shapes a
// DEM calibration meets (power laws, one target mostly stiffness, the other mostly mu_r).
Prediction cu_like(const std::vector<double>& p) {
  const double k = p[0] / 1e8, mu = p[1];
  return {{80e6 * std::pow(k, 0.6) * (1 + 0.5 * mu), 200e3 * std::pow(0.2 + mu, 0.7) * std::pow(k, 0.05)}, {0, 0}};
}

TEST(Calibration, NonlinearModelRecoversKnownParameters) {
  const std::vector<double> truth = {1.5e8, 0.25};
  const Prediction y = cu_like(truth);
  const std::vector<FreeParameter> priors = {{"material.contact.normal.E", 2e7, 5e8, 1e8},
                                             {"material.contact.rolling.mu_r", 0.0, 0.5, 0.1}};
  const CalibrationResult r =
      calibrate(priors, {{"initial_modulus", y.value[0], 0.05 * y.value[0]}, {"peak_q", y.value[1], 0.05 * y.value[1]}},
                cu_like);
  ASSERT_FALSE(r.refused) << r.reason;
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value[0] / truth[0], 1.0, 1e-4);
  EXPECT_NEAR(r.value[1], truth[1], 1e-4);
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(r.lo95[j], truth[j]);
    EXPECT_GE(r.hi95[j], truth[j]);
  }
  EXPECT_GT(r.chi2_before, 1.0);
  EXPECT_LT(r.chi2_after, 1e-6);
  // The standard deviations against the analytic Jacobian at the truth (priors of widths 4.8e8
  // and 0.5, so the prior-width scaling is exercised): (J^T W J)^-1 with W = 1/s^2. The 5%
  // steps' central-difference error is ~0.2% here; 2% is the tolerance.
  const double E = y.value[0], q = y.value[1], k = truth[0], mu = truth[1];
  Eigen::Matrix2d J;
  J << 0.6 * E / k, 0.5 * E / (1 + 0.5 * mu), 0.05 * q / k, 0.7 * q / (0.2 + mu);
  const Eigen::Vector2d s(0.05 * E, 0.05 * q);
  const Eigen::Matrix2d W = s.cwiseInverse().cwiseAbs2().asDiagonal();
  const Eigen::Matrix2d C = (J.transpose() * W * J).inverse();
  EXPECT_NEAR(r.sd[0] / std::sqrt(C(0, 0)), 1.0, 0.02);
  EXPECT_NEAR(r.sd[1] / std::sqrt(C(1, 1)), 1.0, 0.02);
}

// Targets with Gaussian noise of their stated sigma: the 95% interval of each parameter covers
// the truth in 95% of 4000 fits (seed fixed: 0.957 and 0.953). The band is three binomial
// standard deviations, 0.95 +- 3 sqrt(0.95 * 0.05 / 4000) = [0.940, 0.960]; the priors are wide
// enough (sd ~ 0.005 against a width of 1) that clipping never matters.
TEST(Calibration, IntervalsCoverTheTruthAtTheirNominalRate) {
  const Eigen::Vector2d truth(0.3, 0.7), sigma(0.01, 0.02);
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> z(0.0, 1.0);
  const int draws = 4000;
  int cover[2] = {0, 0};
  for (int k = 0; k < draws; ++k) {
    const Eigen::Vector2d y = kA * truth;
    const double y1 = y(0) + sigma(0) * z(rng), y2 = y(1) + sigma(1) * z(rng);
    const CalibrationResult r = calibrate(unit_priors(), {{"y1", y1, sigma(0)}, {"y2", y2, sigma(1)}}, linear);
    ASSERT_FALSE(r.refused) << r.reason;
    for (int j = 0; j < 2; ++j) cover[j] += r.lo95[j] <= truth(j) && truth(j) <= r.hi95[j];
  }
  for (int j = 0; j < 2; ++j) {
    const double rate = double(cover[j]) / draws;
    RecordProperty("coverage_" + std::to_string(j), std::to_string(rate));
    EXPECT_GE(rate, 0.940) << "parameter " << j;
    EXPECT_LE(rate, 0.960) << "parameter " << j;
  }
}

TEST(Calibration, RefusesMoreFreeParametersThanTargets) {
  auto three = [](const std::vector<double>& p) { return Prediction{{p[0] + p[1], p[1] + p[2]}, {0, 0}}; };
  const CalibrationResult r =
      calibrate({{"a", 0, 1, 0.5}, {"b", 0, 1, 0.5}, {"c", 0, 1, 0.5}}, {{"y1", 1.0, 0.01}, {"y2", 1.0, 0.01}}, three);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("3 parameters are free but only 2 targets"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("fix 1 of 'a', 'b', 'c'"), std::string::npos) << r.reason;
}

TEST(Calibration, RefusesAParameterNoTargetDepends) {
  auto blind = [](const std::vector<double>& p) { return Prediction{{2 * p[0], 3 * p[0]}, {0, 0}}; };
  const CalibrationResult r = calibrate(unit_priors(), {{"y1", 1.0, 0.01}, {"y2", 1.5, 0.01}}, blind);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("no target responds to 'b'"), std::string::npos) << r.reason;
}

TEST(Calibration, RefusesAParameterDeterminedToLessThanHalfItsPrior) {
  // b moves the targets by 0.002 over its whole prior, against sigmas of 0.01: sd ~ 3.5 widths.
  auto weak = [](const std::vector<double>& p) {
    return Prediction{{p[0] + 0.002 * p[1], 2 * p[0] - 0.002 * p[1]}, {0, 0}};
  };
  const CalibrationResult r = calibrate(unit_priors(), {{"y1", 0.5, 0.01}, {"y2", 1.0, 0.01}}, weak);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("determined only 'b' to"), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("'a'"), std::string::npos) << r.reason;
}

// The bound itself: b's sd is sigma / c in prior widths; 0.45 passes, 0.55 is refused.
TEST(Calibration, TheHalfWidthBoundIsWhereItIsStated) {
  for (const double sd : {0.45, 0.55}) {
    const double c = 0.01 / sd;
    auto model = [c](const std::vector<double>& p) { return Prediction{{p[0], c * p[1]}, {0, 0}}; };
    const CalibrationResult r = calibrate(unit_priors(), {{"y1", 0.5, 0.01}, {"y2", c * 0.5, 0.01}}, model);
    EXPECT_EQ(r.refused, sd > 0.5) << "sd " << sd << ": " << r.reason;
    if (!r.refused) {
      EXPECT_NEAR(r.sd[1], sd, 1e-9);
    }
  }
}

// A noisy model (an ensemble's se 0.05 on each prediction) in which b does nothing: its slopes
// are noise (|difference| <= 2 sqrt(3) se over a 0.1 stencil, under 3 standard errors), so it is
// refused; a's slopes (20, 30) stand far above their noise (0.71).
TEST(Calibration, RefusesAParameterFittedOnlyToTheModelsNoise) {
  auto noisy = [](const std::vector<double>& p) {
    auto wiggle = [&](double phase) { return std::sqrt(3.0) * 0.05 * std::sin(1e4 * (p[0] + 7 * p[1]) + phase); };
    return Prediction{{20 * p[0] + wiggle(0), 30 * p[0] + wiggle(1)}, {0.05, 0.05}};
  };
  const CalibrationResult r = calibrate(unit_priors(), {{"y1", 10, 0.1}, {"y2", 15, 0.1}}, noisy);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("no target responds to 'b' beyond the model's own noise"), std::string::npos) << r.reason;
}

TEST(Calibration, ATargetWithoutUncertaintyIsAnError) {
  EXPECT_THROW(calibrate(unit_priors(), {{"y1", 1, 0.0}, {"y2", 1, 0.1}}, linear), std::invalid_argument);
}

TEST(Calibration, NoiseSizedStepsOnly) {
  CalibrationOptions o;
  o.step_fraction = 0.01;
  EXPECT_THROW(calibrate(unit_priors(), {{"y1", 1, 0.1}, {"y2", 1, 0.1}}, linear, o), std::invalid_argument);
}

// An ensemble on common random numbers: each packing k adds the same offset c_k at every point
// (a packing effect 20x the response), so the means' se is large but per-packing slopes are
// exact. With samples the rule sees the slope; without them it must call it noise.
Prediction shared_packings(const std::vector<double>& p, bool with_samples) {
  const double offsets[4] = {-2.0, 0.5, 1.9, -0.4};
  Prediction y;
  std::vector<double> v;
  double m = 0;
  for (double c : offsets) v.push_back(0.1 * p[0] + c), m += v.back() / 4;
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  y.value = {m};
  y.se = {std::sqrt(ss / 3 / 4)};
  if (with_samples) y.samples = {v};
  return y;
}

TEST(Calibration, PairedSamplesSeparateTheSlopeFromThePackingsScatter) {
  const std::vector<FreeParameter> prior = {{"a", 0.0, 1.0, 0.5}};
  const std::vector<Target> target = {{"y", shared_packings({0.3}, false).value[0], 0.005}};
  const auto paired = [](const std::vector<double>& p) { return shared_packings(p, true); };
  const auto unpaired = [](const std::vector<double>& p) { return shared_packings(p, false); };
  const CalibrationResult without = calibrate(prior, target, unpaired);
  EXPECT_TRUE(without.ill_posed) << without.reason;
  EXPECT_NE(without.reason.find("no target responds to 'a'"), std::string::npos) << without.reason;
  // With samples the slope passes the noise test; the means' se (0.95) still sets s, so the
  // parameter stays undetermined at 0.1 per unit over a prior of 1: refused for its width.
  const CalibrationResult with = calibrate(prior, target, paired);
  EXPECT_TRUE(with.ill_posed);
  EXPECT_EQ(with.reason.find("no target responds"), std::string::npos) << with.reason;
  EXPECT_NE(with.reason.find("of its prior width"), std::string::npos) << with.reason;
}

// The intervals' quantile: Student's t at the Welch-Satterthwaite dof of the model's se.
TEST(Calibration, SmallEnsemblesWidenTheIntervalsByStudentsT) {
  const std::vector<FreeParameter> prior = {{"a", 0.0, 1.0, 0.5}};
  // 4 packings, se 0.02 against sigma 0 (not allowed: tiny instead): nu ~ 3, t = 3.182.
  const auto model = [](const std::vector<double>& p) {
    Prediction y;
    const double d[4] = {-0.02, 0.03, 0.02, -0.03};  // sd 0.0294, se 0.0147
    std::vector<double> v;
    for (double x : d) v.push_back(p[0] + x);
    y.value = {p[0]};
    y.se = {std::sqrt((0.0004 + 0.0009 + 0.0004 + 0.0009) / 3 / 4)};
    y.samples = {v};
    return y;
  };
  const CalibrationResult r = calibrate(prior, {{"y", 0.4, 1e-6}}, model);
  ASSERT_FALSE(r.refused) << r.reason;
  EXPECT_NEAR(r.value[0], 0.4, 1e-3);
  EXPECT_NEAR(r.quantile, 3.182446, 1e-3);
  EXPECT_NEAR(r.hi95[0] - r.lo95[0], 2 * 3.182446 * r.sd[0], 1e-6);
  // Without samples (an exact model's se), the normal quantile.
  const CalibrationResult e = calibrate(prior, {{"y", 0.4, 0.01}}, [](const std::vector<double>& p) {
    return Prediction{{p[0]}, {0.0}, {}};
  });
  EXPECT_NEAR(e.quantile, 1.959964, 1e-6);
}

// A forward model's own exception (a stop request) leaves the fit as it was thrown.
TEST(Calibration, TheForwardModelsExceptionReachesTheCaller) {
  struct Stop {};
  int calls = 0;
  const auto model = [&](const std::vector<double>& p) {
    if (++calls == 8) throw Stop{};
    return Prediction{{2 * p[0]}, {0.0}, {}};
  };
  EXPECT_THROW(calibrate({{"a", 0.0, 1.0, 0.5}}, {{"y", 0.3, 0.01}}, model), Stop);
}

}  // namespace
}  // namespace liq::loop
