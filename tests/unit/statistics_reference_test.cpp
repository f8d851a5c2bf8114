// The censored-data statistics of issue 11 against published examples and closed forms, and
// their behaviour at the edges (no estimate, unbounded edges, a packing seen at some levels).
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_linalg.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "stats/censored_lognormal.hpp"
#include "stats/censored_mixed.hpp"
#include "stats/censored_normal.hpp"
#include "stats/intervals.hpp"
#include "stats/lognormal_gof.hpp"
#include "stats/mixed_resistance_curve.hpp"
#include "stats/random.hpp"

namespace liq::stats {
namespace {

// Class-H insulation motorettes (Nelson & Hahn 1972, Technometrics 14:247; R MASS::motors):
// hours to failure at 150, 170, 190, 220 C, 10 units each, + = censored at the test's end.
struct Motorettes {
  std::vector<std::vector<double>> x;  // [1, 1000 / (T + 273.2)]
  std::vector<double> y;               // log10 hours
  std::vector<bool> censored;
};
Motorettes motorettes() {
  struct Group {
    double T;
    std::vector<double> failures;
    int n_censored;
    double end;
  };
  const std::vector<Group> groups = {{150, {}, 10, 8064},
                                     {170, {1764, 2772, 3444, 3542, 3780, 4860, 5196}, 3, 5448},
                                     {190, {408, 408, 1344, 1344, 1440}, 5, 1680},
                                     {220, {408, 408, 504, 504, 504}, 5, 528}};
  Motorettes m;
  for (const auto& g : groups) {
    const double v = 1000.0 / (g.T + 273.2);
    for (double t : g.failures) m.x.push_back({1.0, v}), m.y.push_back(std::log10(t)), m.censored.push_back(false);
    for (int k = 0; k < g.n_censored; ++k)
      m.x.push_back({1.0, v}), m.y.push_back(std::log10(g.end)), m.censored.push_back(true);
  }
  return m;
}

TEST(CensoredNormalReference, MotoretteMaximumLikelihood) {
  // Schmee & Hahn (1979), Technometrics 21:417, the maximum-likelihood line for these data:
  // log10 hours = -6.019 + 4.311 * 1000/(T + 273.2), sigma = 0.2592 (the same figures are the
  // MLE of the EM examples on these data, e.g. Tanner, Tools for Statistical Inference).
  const Motorettes m = motorettes();
  const CensoredFit f = fit_censored_normal(m.x, m.y, m.censored);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.beta[0], -6.019, 5e-4);
  EXPECT_NEAR(f.beta[1], 4.311, 5e-4);
  EXPECT_NEAR(f.sigma, 0.2592, 5e-5);

  // Standard errors: the closed-form observed information of the censored normal likelihood in
  // (beta, ln sigma), with h = phi(r)/Q(r), h' = h (h - r):
  //   liquefied: -x x'/s^2, -2 x r/s, -2 r^2;  censored: -x x' h'/s^2, -x (r h' + h)/s, -r (r h' + h).
  gsl_matrix* I = gsl_matrix_calloc(3, 3);
  for (std::size_t i = 0; i < m.y.size(); ++i) {
    const double s = f.sigma, r = (m.y[i] - f.beta[0] * m.x[i][0] - f.beta[1] * m.x[i][1]) / s;
    double bb, bs, ss;
    if (!m.censored[i]) {
      bb = 1 / (s * s), bs = 2 * r / s, ss = 2 * r * r;
    } else {
      const double h = gsl_cdf_ugaussian_Q(r) > 0 ? std::exp(-0.5 * r * r) / std::sqrt(2 * M_PI) / gsl_cdf_ugaussian_Q(r) : r;
      const double h1 = h * (h - r);
      bb = h1 / (s * s), bs = (r * h1 + h) / s, ss = r * (r * h1 + h);
    }
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) *gsl_matrix_ptr(I, a, b) += bb * m.x[i][a] * m.x[i][b];
      *gsl_matrix_ptr(I, a, 2) += bs * m.x[i][a];
      *gsl_matrix_ptr(I, 2, a) += bs * m.x[i][a];
    }
    *gsl_matrix_ptr(I, 2, 2) += ss;
  }
  ASSERT_EQ(gsl_linalg_cholesky_decomp1(I), 0);
  gsl_linalg_cholesky_invert(I);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(f.cov[a][b], gsl_matrix_get(I, a, b), 1e-4 * std::abs(gsl_matrix_get(I, a, a))) << a << b;
  RecordProperty("se_intercept", std::to_string(std::sqrt(f.cov[0][0])));
  RecordProperty("se_slope", std::to_string(std::sqrt(f.cov[1][1])));
  gsl_matrix_free(I);
}

TEST(CensoredNormalReference, OneSampleMleAgreesWithTheRegressionFit) {
  // The 170 C group alone (7 failures, 3 censored at 5448 h): the one-sample MLE (Newton on the
  // score in (mu/sigma, 1/sigma)) against fit_censored_normal (BFGS in (mu, ln sigma)).
  const Motorettes m = motorettes();
  std::vector<double> y(m.y.begin() + 10, m.y.begin() + 20);
  std::vector<bool> c(m.censored.begin() + 10, m.censored.begin() + 20);
  const NormalMle a = censored_normal_mle(y, c);
  const CensoredFit b = fit_censored_normal(std::vector<std::vector<double>>(10, {1.0}), y, c);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(a.mu, b.beta[0], 1e-7);
  EXPECT_NEAR(a.sigma, b.sigma, 1e-7);
  EXPECT_NEAR(a.log_likelihood, b.log_likelihood, 1e-9);
  EXPECT_NEAR(censored_normal_profile_loglik(y, c, a.mu), a.log_likelihood, 1e-10);
}

TEST(CensoredLogNormalInterval, EqualsTheTIntervalWithoutCensoring) {
  const std::vector<double> y = {1.2, 0.4, 2.9, 3.3, 2.2, 1.7};
  const std::vector<bool> none(y.size(), false);
  const LogMedianInterval r = censored_lognormal_interval(y, none);
  const Interval t = t_interval(y);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.method, "t");
  EXPECT_EQ(r.mu.estimate, t.estimate);
  EXPECT_EQ(r.mu.lo, t.lo);
  EXPECT_EQ(r.mu.hi, t.hi);
  // The profile machinery with nu = n - 1 gives the same interval: the uncensored deviance is
  // n ln(1 + T^2/(n - 1)), T the t statistic (so the threshold n ln(1 + t^2/(n-1)) is exact).
  const LogMedianInterval p = censored_normal_profile_interval(y, none, double(y.size() - 1));
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.method, "profile");
  EXPECT_NEAR(p.mu.estimate, t.estimate, 1e-9);
  EXPECT_NEAR(p.mu.lo, t.lo, 1e-7);
  EXPECT_NEAR(p.mu.hi, t.hi, 1e-7);
  EXPECT_NEAR(profile_threshold(1e7), 3.841459, 1e-5);  // chi^2_1 0.95 quantile as nu -> inf
}

TEST(CensoredLogNormalInterval, CensoredSampleEdges) {
  // Censoring widens the interval upward against treating the limit as liquefaction, and the
  // interval is the profile's: its edges are where the deviance equals the threshold.
  const std::vector<double> y = {1.2, 0.4, 2.9, 2.2, 1.7, 3.0, 3.0, 3.0};
  const std::vector<bool> c = {false, false, false, false, false, true, true, true};
  const LogMedianInterval r = censored_lognormal_interval(y, c);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.method, "profile");
  EXPECT_EQ(r.events, 5);
  EXPECT_DOUBLE_EQ(r.df, 4.0);
  EXPECT_LT(r.mu.lo, r.mu.estimate);
  EXPECT_GT(r.mu.hi, r.mu.estimate);
  EXPECT_GT(r.mu.estimate, mean(y));
  const double l_hat = censored_normal_profile_loglik(y, c, r.mu.estimate), T = profile_threshold(4.0);
  EXPECT_NEAR(2 * (l_hat - censored_normal_profile_loglik(y, c, r.mu.lo)), T, 1e-6);
  EXPECT_NEAR(2 * (l_hat - censored_normal_profile_loglik(y, c, r.mu.hi)), T, 1e-6);
}

TEST(CensoredLogNormalInterval, NoEstimateWithoutTwoLiquefiedAndDegenerateSamples) {
  // One liquefied replica: no finite MLE; the summary falls back to order statistics.
  LogMedianInterval r = censored_lognormal_interval({1.0, 3.0, 3.0}, {false, true, true});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.method, "none");
  EXPECT_FALSE(censored_lognormal_interval({3.0, 3.0}, {true, true}).ok);
  // Identical liquefied replicas, nothing censored: t's zero-width interval, as t_interval.
  r = censored_lognormal_interval({2.0, 2.0, 2.0}, {false, false, false});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.mu.lo, 2.0);
  EXPECT_EQ(r.mu.hi, 2.0);
  // Identical liquefied replicas with a censored one above them: a finite MLE (the censored
  // replica bounds sigma below), a proper interval.
  r = censored_lognormal_interval({2.0, 2.0, 3.0}, {false, false, true});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(std::isfinite(r.mu.estimate));
  EXPECT_LT(r.mu.lo, r.mu.estimate);
  EXPECT_GT(r.mu.hi, r.mu.estimate);
  // ... censored only below them: sigma -> 0 at mu = 2, no finite MLE.
  EXPECT_FALSE(censored_lognormal_interval({2.0, 2.0, 1.0}, {false, false, true}).ok);
}

TEST(CensoredLogNormalInterval, HeavyCensoringNeverGivesNaN) {
  // 2 liquefied of 12: nu = 1, the widest threshold; edges are finite or +-inf, never NaN.
  std::vector<double> y(12, 2.0);
  std::vector<bool> c(12, true);
  y[0] = 0.3, y[1] = 1.1, c[0] = c[1] = false;
  const LogMedianInterval r = censored_lognormal_interval(y, c);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(std::isnan(r.mu.lo) || std::isnan(r.mu.hi));
  EXPECT_LT(r.mu.lo, r.mu.estimate);
  EXPECT_GT(r.mu.hi, 2.0);  // most replicas outlasted ln N = 2: the median is above it
}

// Rail data (Devore 2000; Pinheiro & Bates 2000, Mixed-Effects Models in S and S-PLUS, sec.
// 1.1): ultrasonic travel time (ns - 36100) of 6 rails, 3 measurements each.
const std::vector<std::vector<double>> kRail = {{55, 53, 54}, {26, 37, 32}, {78, 91, 85},
                                                {92, 100, 96}, {49, 51, 50}, {80, 85, 83}};

TEST(CensoredMixedReference, RailMaximumLikelihood) {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  std::vector<long> rail;
  for (std::size_t j = 0; j < kRail.size(); ++j)
    for (double v : kRail[j]) x.push_back({1.0}), y.push_back(v), rail.push_back(long(j));
  MixedOptions o;
  o.covariance = true;
  const MixedFit f = fit_censored_mixed(x, y, std::vector<bool>(y.size(), false), rail, o);
  ASSERT_TRUE(f.ok);
  // Published (nlme, lme(travel ~ 1, random = ~1 | Rail, method = "ML"); Pinheiro & Bates):
  // intercept 66.5, sd(Rail) 22.62435, residual sd 4.020779.
  EXPECT_NEAR(f.beta[0], 66.5, 1e-6);
  EXPECT_NEAR(f.tau, 22.62435, 5e-6);
  EXPECT_NEAR(f.sigma, 4.020779, 5e-7);
  // Closed form of the balanced one-way ML fit (Searle, Casella & McCulloch 1992, Variance
  // Components, ch. 3):
  // sigma^2 = SSW / (a (n - 1)), tau^2 = (SSB / a - sigma^2) / n, SSB = n sum (ybar_j - ybar)^2,
  //   l = -N/2 ln 2 pi - a (n-1)/2 ln sigma^2 - a/2 ln lambda - SSW/(2 sigma^2) - SSB/(2 lambda),
  // lambda = sigma^2 + n tau^2; se(mean) = sqrt(lambda / (a n)).
  const double a = 6, n = 3, N = a * n;
  double grand = 0, ssw = 0, ssb = 0;
  for (const auto& r : kRail)
    for (double v : r) grand += v / N;
  for (const auto& r : kRail) {
    const double m = (r[0] + r[1] + r[2]) / n;
    for (double v : r) ssw += (v - m) * (v - m);
    ssb += n * (m - grand) * (m - grand);
  }
  const double s2 = ssw / (a * (n - 1)), t2 = (ssb / a - s2) / n, lambda = s2 + n * t2;
  const double l = -N / 2 * std::log(2 * M_PI) - a * (n - 1) / 2 * std::log(s2) - a / 2 * std::log(lambda) -
                   ssw / (2 * s2) - ssb / (2 * lambda);
  EXPECT_DOUBLE_EQ(grand, 66.5);
  EXPECT_NEAR(std::sqrt(s2), 4.020779, 5e-7);  // the closed form reproduces the published fit
  EXPECT_NEAR(std::sqrt(t2), 22.62435, 5e-6);
  EXPECT_NEAR(f.sigma, std::sqrt(s2), 1e-6);
  EXPECT_NEAR(f.tau, std::sqrt(t2), 1e-5);
  EXPECT_NEAR(f.log_likelihood, l, 1e-8);
  ASSERT_FALSE(f.cov.empty());
  EXPECT_NEAR(std::sqrt(f.cov[0][0]), std::sqrt(lambda / N), 1e-5);
}

// ln N = alpha + beta ln CSR with residuals summing to zero in every packing (no packing
// effect at all), two responses censored at N = 40.
struct CurveData {
  std::vector<std::vector<double>> x;
  std::vector<double> y, csr, N;
  std::vector<bool> censored;
  std::vector<long> packing;
};
CurveData no_packing_effect() {
  const double e[6][3] = {{-0.5, 0, 0.5}, {0.5, -0.5, 0}, {0, 0.5, -0.5}, {-0.4, 0.4, 0}, {0.4, 0, -0.4}, {0, -0.4, 0.4}};
  const double levels[3] = {0.10, 0.13, 0.17}, limit = std::log(40.0);
  CurveData d;
  for (int j = 0; j < 6; ++j)
    for (int l = 0; l < 3; ++l) {
      const double v = -4.0 - 3.3 * std::log(levels[l]) + e[j][l];
      d.x.push_back({1.0, std::log(levels[l])});
      d.censored.push_back(v > limit);
      d.y.push_back(std::min(v, limit));
      d.csr.push_back(levels[l]), d.N.push_back(std::exp(d.y.back())), d.packing.push_back(j);
    }
  return d;
}

TEST(CensoredMixedReference, TauAtZeroIsTheCensoredRegression) {
  // No packing effect in the data: the mixed model's tau goes to its boundary 0, where the
  // model is fit_censored_normal's (an independent fit: different parametrisation, optimiser
  // and likelihood code), estimates and standard errors alike.
  const CurveData d = no_packing_effect();
  ASSERT_EQ(std::count(d.censored.begin(), d.censored.end(), true), 2);
  MixedOptions o;
  o.covariance = true;
  const MixedFit m = fit_censored_mixed(d.x, d.y, d.censored, d.packing, o);
  const CensoredFit f = fit_censored_normal(d.x, d.y, d.censored);
  ASSERT_TRUE(m.ok && f.ok);
  EXPECT_LT(m.tau, 1e-4);
  EXPECT_NEAR(m.beta[0], f.beta[0], 1e-5);
  EXPECT_NEAR(m.beta[1], f.beta[1], 1e-5);
  EXPECT_NEAR(m.sigma, f.sigma, 1e-6);
  EXPECT_NEAR(m.log_likelihood, f.log_likelihood, 1e-9);
  ASSERT_FALSE(m.cov.empty());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(std::sqrt(m.cov[a][a]), std::sqrt(f.cov[a][a]), 1e-4) << a;
  // And the marginal likelihood at tau = 0 is the censored normal likelihood exactly.
  EXPECT_NEAR(censored_mixed_loglik(d.x, d.y, d.censored, d.packing, f.beta, f.sigma, 0.0), f.log_likelihood, 1e-10);
}

TEST(CensoredMixedReference, QuadratureConverges) {
  // Packing effect twice the scatter (the coverage study's design), half censored: 20 nodes
  // against 80 on the same parameters.
  Random rng(3);
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  std::vector<bool> c;
  std::vector<long> p;
  for (int j = 0; j < 8; ++j) {
    const double u = rng.normal(0, 1.2);
    for (double s : {0.10, 0.13, 0.17}) {
      const double v = -4.1 - 3.33 * std::log(s) + u + rng.normal(0, 0.6);
      x.push_back({1.0, std::log(s)}), c.push_back(v > 2.7), y.push_back(std::min(v, 2.7)), p.push_back(j);
    }
  }
  const double l20 = censored_mixed_loglik(x, y, c, p, {-4.1, -3.33}, 0.6, 1.2, 20);
  const double l80 = censored_mixed_loglik(x, y, c, p, {-4.1, -3.33}, 0.6, 1.2, 80);
  EXPECT_NEAR(l20, l80, 1e-5);
  // The same likelihood is even in tau (u = tau z with z symmetric).
  EXPECT_NEAR(censored_mixed_loglik(x, y, c, p, {-4.1, -3.33}, 0.6, -1.2, 20), l20, 1e-12);
}

TEST(CensoredMixedReference, WarmStartFarFromTheOptimum) {
  // 8 packings x 3 levels, 18 of 24 censored at N = 14.91, and a start with tau = 10 sigma:
  // the quadrature's nodes move with the parameters, and unless the gradient includes that
  // motion BFGS stalls at the start (found in the coverage study: 1000 iterations, no step).
  const std::vector<double> N = {8.4,   14.91, 5.1,   14.91, 14.91, 14.91, 14.91, 14.91, 14.91, 14.91, 14.91, 14.91,
                                 14.91, 14.91, 14.91, 14.91, 14.91, 8.04,  14.91, 13.8,  7.31,  14.91, 14.91, 14.91};
  const double c0 = std::log(0.1) + 1.78;  // a point of the profile of a = CSR at N = 1
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  std::vector<bool> c;
  std::vector<long> p;
  for (std::size_t i = 0; i < N.size(); ++i) {
    x.push_back({std::log(std::vector<double>{0.10, 0.13, 0.17}[i % 3]) - c0});
    y.push_back(std::log(N[i])), c.push_back(N[i] > 14.9), p.push_back(long(i / 3));
  }
  MixedFit start;
  start.ok = true, start.beta = {-2.347}, start.sigma = 0.572, start.tau = 6.05;
  MixedOptions o;
  o.start = &start;
  const MixedFit warm = fit_censored_mixed(x, y, c, p, o), cold = fit_censored_mixed(x, y, c, p);
  ASSERT_TRUE(warm.ok && cold.ok);
  EXPECT_LT(warm.iterations, 100);
  EXPECT_NEAR(warm.log_likelihood, cold.log_likelihood, 1e-8);
  EXPECT_NEAR(warm.tau, cold.tau, 1e-3);
}

// A campaign from the mixed model itself: J packings at every level, censored at `limit`.
CurveData campaign(int J, double limit, std::uint64_t seed, double beta = -1 / 0.3, double tau = 1.2) {
  Random rng(seed);
  const double alpha = std::log(15.0) - beta * std::log(0.13);
  CurveData d;
  for (int j = 0; j < J; ++j) {
    const double u = rng.normal(0, tau);
    for (double s : {0.10, 0.13, 0.17}) {
      const double v = alpha + beta * std::log(s) + u + rng.normal(0, 0.6);
      d.csr.push_back(s), d.censored.push_back(v > std::log(limit));
      d.N.push_back(std::min(std::exp(v), limit)), d.packing.push_back(j);
    }
  }
  return d;
}

TEST(MixedResistanceCurve, RecoversTheCurveWithPackingEffects) {
  const CurveData d = campaign(60, 60.0, 17);
  const MixedCurve c = fit_mixed_resistance_curve(d.csr, d.N, d.censored, d.packing);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.levels, 3);
  EXPECT_EQ(c.packings, 60);
  EXPECT_EQ(c.method, "profile");
  const double crr15 = 0.13, a = std::exp(std::log(0.13) + 0.3 * std::log(15.0));  // CSR = a N^-b
  EXPECT_LT(c.b.lo, 0.3);
  EXPECT_GT(c.b.hi, 0.3);
  EXPECT_LT(c.crr15.lo, crr15);
  EXPECT_GT(c.crr15.hi, crr15);
  EXPECT_LT(c.a.lo, a);
  EXPECT_GT(c.a.hi, a);
  EXPECT_LT(c.crr15.lo, c.crr15.estimate);
  EXPECT_GT(c.crr15.hi, c.crr15.estimate);
  EXPECT_NEAR(c.tau, 1.2, 0.35);
  EXPECT_NEAR(c.sigma, 0.6, 0.12);
  EXPECT_FALSE(c.crr15_extrapolated);
  EXPECT_NEAR(c.b.estimate, -1 / c.beta, 1e-12);
  EXPECT_NEAR(c.crr15.estimate, std::exp((std::log(15.0) - c.alpha) / c.beta), 1e-12);
}

TEST(MixedResistanceCurve, PackingAtSomeLevelsOnly) {
  // Drop the highest level of every other packing: the fit uses what each packing has.
  CurveData d = campaign(10, 60.0, 5), e;
  for (std::size_t i = 0; i < d.csr.size(); ++i)
    if (!(d.packing[i] % 2 == 1 && d.csr[i] == 0.17))
      e.csr.push_back(d.csr[i]), e.N.push_back(d.N[i]), e.censored.push_back(d.censored[i]), e.packing.push_back(d.packing[i]);
  const MixedCurve c = fit_mixed_resistance_curve(e.csr, e.N, e.censored, e.packing);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.packings, 10);
  EXPECT_LT(c.b.lo, c.b.estimate);
  EXPECT_GT(c.b.hi, c.b.estimate);
}

TEST(MixedResistanceCurve, UnboundedEdgesAndNoCurve) {
  // A nearly flat campaign: beta's interval reaches 0, so b is unbounded above (+inf, never NaN).
  const CurveData flat = campaign(4, 1e9, 8, -0.3);
  const MixedCurve c = fit_mixed_resistance_curve(flat.csr, flat.N, flat.censored, flat.packing);
  ASSERT_TRUE(c.ok);
  EXPECT_LT(c.beta, 0);
  EXPECT_TRUE(std::isinf(c.b.hi));
  EXPECT_GT(c.b.lo, 0);
  EXPECT_FALSE(std::isnan(c.crr15.lo) || std::isnan(c.crr15.hi));
  EXPECT_LT(c.crr15.lo, c.crr15.estimate);
  EXPECT_GT(c.crr15.hi, c.crr15.estimate);
  // Resistance rising with CSR: no curve.
  const CurveData up = campaign(6, 1e9, 9, +2.0);
  EXPECT_FALSE(fit_mixed_resistance_curve(up.csr, up.N, up.censored, up.packing).ok);
  // One CSR level: no curve.
  EXPECT_FALSE(fit_mixed_resistance_curve({0.1, 0.1, 0.1}, {5, 6, 7}, {false, false, false}, {0, 1, 2}).ok);
  // Too few liquefied within packings to tell sigma from tau (d - J_d - 1 < 1): no curve.
  EXPECT_FALSE(fit_mixed_resistance_curve({0.1, 0.13, 0.17, 0.1, 0.13, 0.17}, {40, 40, 5, 40, 9, 3},
                                          {true, true, false, true, false, false}, {0, 0, 0, 1, 1, 1})
                   .ok);
}

TEST(MixedResistanceCurve, FlagsExtrapolatedCrr15) {
  const CurveData d = campaign(8, 1e9, 12);
  std::vector<double> N = d.N;
  for (double& v : N) v *= 40;  // every N_L well above 15
  const MixedCurve c = fit_mixed_resistance_curve(d.csr, N, d.censored, d.packing);
  ASSERT_TRUE(c.ok);
  EXPECT_TRUE(c.crr15_extrapolated);
}

TEST(LogNormalGoodnessOfFit, AndersonDarlingClosedForm) {
  // Uncensored, the statistic is Anderson & Darling's (1954) own:
  //   A^2 = -n - (1/n) sum (2i - 1) [ln F(y_(i)) + ln(1 - F(y_(n+1-i)))].
  std::vector<double> y = {0.3, -1.2, 0.8, 2.1, 0.0, -0.4, 1.5, 0.9, -2.0, 0.2, 1.1, 0.6};
  const double mu = 0.2, s = 1.1;
  const double a = censored_anderson_darling(y, std::vector<bool>(y.size(), false), mu, s);
  std::sort(y.begin(), y.end());
  const double n = double(y.size());
  double A = -n;
  for (std::size_t i = 1; i <= y.size(); ++i)
    A -= (2.0 * double(i) - 1) / n *
         (std::log(gsl_cdf_gaussian_P(y[i - 1] - mu, s)) + std::log(gsl_cdf_gaussian_Q(y[y.size() - i] - mu, s)));
  EXPECT_NEAR(a, A, 1e-10);
}

TEST(LogNormalGoodnessOfFit, SeededAndSane) {
  const std::vector<double> y = {1.2, 0.4, 2.9, 2.2, 1.7, 0.9, 2.6, 1.4, 3.0, 3.0, 3.0, 3.0};
  const std::vector<bool> c = {false, false, false, false, false, false, false, false, true, true, true, true};
  const GoodnessOfFit a = lognormal_gof(y, c, 11), b = lognormal_gof(y, c, 11);
  EXPECT_EQ(a.p_value, b.p_value);  // the same seed, the same p-value
  EXPECT_GT(a.p_value, 0.0);
  EXPECT_LE(a.p_value, 1.0);
  EXPECT_GT(a.resamples, 450);
  EXPECT_TRUE(std::isnan(lognormal_gof({1.0, 3.0, 3.0}, {false, true, true}, 1).p_value));  // no fit
  // A clearly non-normal sample (two clusters far apart) is rejected.
  std::vector<double> z;
  for (int k = 0; k < 12; ++k) z.push_back(k < 6 ? 0.0 + 0.01 * k : 5.0 + 0.01 * k);
  EXPECT_LT(lognormal_gof(z, std::vector<bool>(12, false), 3).p_value, 0.05);
}

TEST(LogNormalGoodnessOfFit, SizeUnderTheNull) {
  // 1500 log-normal conditions of 12 replicas, half censored at one limit: the test should
  // reject ~5% at the 5% level (binomial sd 0.6%). Without the censored count held fixed in
  // the bootstrap it rejected 2.2%.
  Random rng(77);
  int rejected = 0, tested = 0;
  for (int r = 0; r < 1500; ++r) {
    std::vector<double> y(12);
    std::vector<bool> c(12);
    for (int i = 0; i < 12; ++i) {
      const double v = rng.normal(0, 1);
      c[i] = v > 0, y[i] = std::min(v, 0.0);
    }
    const GoodnessOfFit g = lognormal_gof(y, c, 1000 + r, 199);
    if (!std::isfinite(g.p_value)) continue;
    ++tested, rejected += g.p_value < 0.05 ? 1 : 0;
  }
  const double size = double(rejected) / double(tested);
  RecordProperty("size", std::to_string(size));
  EXPECT_GT(size, 0.03);
  EXPECT_LT(size, 0.075);
}

}  // namespace
}  // namespace liq::stats
