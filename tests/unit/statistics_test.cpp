// src/stats against published or hand-computed values (issue 4, acceptance 1).
#include <gtest/gtest.h>

#include <cmath>

#include "stats/bootstrap.hpp"
#include "stats/censored_normal.hpp"
#include "stats/intervals.hpp"
#include "stats/kaplan_meier.hpp"
#include "stats/median_life.hpp"
#include "stats/random.hpp"
#include "stats/mixed_resistance_curve.hpp"
#include "stats/two_stage.hpp"

namespace liq::stats {
namespace {

TEST(TInterval, HandComputed) {
  // x = 1..5: mean 3, s = sqrt(2.5), t(0.975, 4) = 2.776445 (tables): 3 -+ 1.96324.
  const Interval r = t_interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(r.estimate, 3.0);
  EXPECT_NEAR(r.lo, 3 - 2.776445 * std::sqrt(2.5 / 5), 1e-6);
  EXPECT_NEAR(r.hi, 3 + 2.776445 * std::sqrt(2.5 / 5), 1e-6);
  EXPECT_NEAR(t_quantile(0.95, 5), 2.570582, 1e-6);
}

TEST(WilsonInterval, NewcombeExamples) {
  // Newcombe (1998), Stat. Med. 17:857, Table I, method 3 (score), to his four decimals.
  struct Case { long x, n; double lo, hi; };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                       Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval r = wilson_interval(c.x, c.n);
    EXPECT_NEAR(r.lo, c.lo, 5e-5) << c.x << "/" << c.n;
    EXPECT_NEAR(r.hi, c.hi, 5e-5) << c.x << "/" << c.n;
  }
}

TEST(Bootstrap, CoverageOnLogNormalSamples) {
  // 2000 samples of n = 50 from a log-normal; the percentile interval on the mean of ln N
  // should cover the true mu about 95% of the time (percentile intervals run slightly narrow
  // at n = 50: ~0.94). With 2000 draws the binomial sd of the coverage is 0.005, so the
  // acceptance band [0.92, 0.97] is 4 to 6 sd wide of 0.945.
  Random rng(20261212);
  const double mu = 1.5, sigma = 0.8;
  int covered = 0;
  const int draws = 2000;
  for (int d = 0; d < draws; ++d) {
    std::vector<double> lnN(50);
    for (double& v : lnN) v = rng.normal(mu, sigma);  // ln N of a log-normal N
    const Interval r = bootstrap_mean_interval(lnN, 1000 + d);
    covered += (r.lo <= mu && mu <= r.hi) ? 1 : 0;
  }
  const double coverage = double(covered) / draws;
  RecordProperty("coverage", std::to_string(coverage));
  EXPECT_GE(coverage, 0.92);
  EXPECT_LE(coverage, 0.97);
}

TEST(KaplanMeier, FreireichSixMP) {
  // Remission times (weeks) of the 6-MP arm, Freireich et al. (1963), as tabulated in Klein &
  // Moeschberger and Kleinbaum; + = censored. Published: S = 0.857, 0.807, 0.753, 0.690,
  // 0.627, 0.538, 0.448 at 6, 7, 10, 13, 16, 22, 23; Greenwood se(S(6)) = 0.076,
  // se(S(23)) = 0.135; median 23 weeks, 95% CI [16, not reached] (R survfit, log band).
  const std::vector<double> t = {6, 6, 6, 6, 7, 9, 10, 10, 11, 13, 16, 17, 19, 20, 22, 23, 25, 32, 32, 34, 35};
  const std::vector<bool> e = {1, 1, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0};
  const KaplanMeier km = kaplan_meier(t, e);
  const std::vector<double> S = {0.857, 0.807, 0.753, 0.690, 0.627, 0.538, 0.448};
  ASSERT_EQ(km.steps.size(), S.size());
  for (std::size_t k = 0; k < S.size(); ++k) EXPECT_NEAR(km.steps[k].survival, S[k], 5e-4);
  EXPECT_NEAR(km.steps.front().se, 0.076, 5e-4);
  EXPECT_NEAR(km.steps.back().se, 0.135, 5e-4);
  EXPECT_EQ(km.steps.front().at_risk, 21);
  EXPECT_DOUBLE_EQ(km.median, 23);
  EXPECT_DOUBLE_EQ(km.median_lo, 16);
  EXPECT_TRUE(std::isnan(km.median_hi));
}

// ln N ~ N(mu, sigma), right-censored at ln(limit).
void draw_censored(Random& rng, int n, double mu, double sigma, double limit, std::vector<double>& y,
                   std::vector<bool>& cens) {
  for (int i = 0; i < n; ++i) {
    const double v = rng.normal(mu, sigma);
    cens.push_back(v > std::log(limit));
    y.push_back(std::min(v, std::log(limit)));
  }
}

TEST(CensoredLogNormal, RecoversKnownParameters) {
  // 4000 replicas, mu = ln 12, sigma = 0.7, cycle limit 10: more than half (60%) censored, as
  // a condition near its endurance limit is.
  Random rng(7);
  std::vector<double> y;
  std::vector<bool> c;
  const double mu = std::log(12.0), sigma = 0.7;
  draw_censored(rng, 4000, mu, sigma, 10, y, c);
  long censored = 0;
  for (bool b : c) censored += b ? 1 : 0;
  EXPECT_GT(censored, 2000);
  const std::vector<std::vector<double>> x(y.size(), {1.0});
  const CensoredFit f = fit_censored_normal(x, y, c);
  ASSERT_TRUE(f.ok);
  const double se_mu = std::sqrt(f.cov[0][0]), se_ls = std::sqrt(f.cov[1][1]);
  // The information-matrix se must exceed the uncensored-theory sigma/sqrt(n) (censoring loses
  // information) and stay within a few times it, and the estimates lie within 3 se of the truth.
  EXPECT_GT(se_mu, sigma / std::sqrt(4000.0));
  EXPECT_LT(se_mu, 3 * sigma / std::sqrt(4000.0));
  EXPECT_NEAR(f.beta[0], mu, 3 * se_mu);
  EXPECT_NEAR(std::log(f.sigma), std::log(sigma), 3 * se_ls);
  // Treating the limit as the liquefaction cycle is biased low by many standard errors:
  // the reason censored replicas must be modelled, never entered as liquefied.
  double naive = 0;
  for (double v : y) naive += v;
  naive /= double(y.size());
  EXPECT_LT(naive, mu - 5 * se_mu);
}

TEST(CensoredLogNormal, NoFiniteEstimateWithoutTwoEvents) {
  const std::vector<std::vector<double>> x(3, {1.0});
  EXPECT_FALSE(fit_censored_normal(x, {1, 3, 3}, {false, true, true}).ok);
  EXPECT_FALSE(fit_censored_normal(x, {3, 3, 3}, {true, true, true}).ok);
}

// The order-statistic interval of the median (stats/median_life.hpp), by hand: at 95% the rank
// k is the largest with P(Bin(n, 1/2) <= k - 1) <= 2.5%: n = 5 none (1/32 = 3.1%), n = 6 and 8
// k = 1 (1/64, 1/256; for n = 8, P(<= 1) = 9/256 = 3.5%), n = 10 k = 2 (11/1024; P(<= 2) =
// 56/1024 = 5.5%). A censored value bounds from below only: it can be a lower edge, never an
// upper one.
TEST(MedianOrderInterval, RanksByHandAndCensoredEdges) {
  auto ln = [](std::vector<double> v) {
    for (double& x : v) x = std::log(x);
    return v;
  };
  const MedianLife five = median_order_interval(ln({1, 2, 3, 4, 5}), std::vector<bool>(5, false));
  EXPECT_EQ(five.ln_median.lo, -INFINITY);
  EXPECT_EQ(five.ln_median.hi, INFINITY);
  EXPECT_NEAR(std::exp(five.ln_median.estimate), 3.0, 1e-12);
  const MedianLife eight = median_order_interval(ln({8, 1, 7, 2, 6, 3, 5, 4}), std::vector<bool>(8, false));
  EXPECT_NEAR(std::exp(eight.ln_median.lo), 1.0, 1e-12);
  EXPECT_NEAR(std::exp(eight.ln_median.hi), 8.0, 1e-12);
  EXPECT_NEAR(std::exp(eight.ln_median.estimate), std::sqrt(20.0), 1e-12);  // mean of ln 4 and ln 5
  const MedianLife ten = median_order_interval(ln({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), std::vector<bool>(10, false));
  EXPECT_NEAR(std::exp(ten.ln_median.lo), 2.0, 1e-12);
  EXPECT_NEAR(std::exp(ten.ln_median.hi), 9.0, 1e-12);
  // Ten replicas, one liquefied at 3 cycles, nine reached the limit of 20.
  std::vector<double> y = ln({3, 20, 20, 20, 20, 20, 20, 20, 20, 20});
  std::vector<bool> c(10, true);
  c[0] = false;
  const MedianLife cens = median_life(y, c);
  EXPECT_EQ(cens.method, "order_statistics");
  EXPECT_TRUE(std::isnan(cens.ln_median.estimate));
  EXPECT_TRUE(cens.median_above_limit);
  EXPECT_NEAR(std::exp(cens.ln_median.lo), 20.0, 1e-9);  // X_(2) is at least the limit
  EXPECT_EQ(cens.ln_median.hi, INFINITY);
  // Half censored (n = 2: 3 liquefied, 20 reached): the median sqrt(3 X), X > 20, is not
  // observed and may lie below the limit: NaN, not "above the limit".
  const MedianLife half = median_life(ln({3, 20}), {false, true});
  EXPECT_TRUE(std::isnan(half.ln_median.estimate));
  EXPECT_FALSE(half.median_above_limit);
  EXPECT_EQ(half.ln_median.lo, -INFINITY);
  // A replica that liquefied exactly at the limit cycle ranks below the censored ones there.
  const MedianLife tie = median_order_interval(ln({2, 20, 20}), {false, false, true});
  EXPECT_NEAR(std::exp(tie.ln_median.estimate), 20.0, 1e-9);
  // Censored at different limits: a censored 5 stands below a liquefied 9 only as a bound, so
  // the median of (4, >5, 9) is not observed.
  const MedianLife mixed = median_order_interval(ln({4, 5, 9}), {false, true, false});
  EXPECT_TRUE(std::isnan(mixed.ln_median.estimate));
  EXPECT_FALSE(mixed.median_above_limit);
  // One replica, liquefied: its value, no interval.
  const MedianLife one = median_life(ln({7}), {false});
  EXPECT_EQ(one.method, "order_statistics");
  EXPECT_NEAR(std::exp(one.ln_median.estimate), 7.0, 1e-12);
  EXPECT_EQ(one.ln_median.lo, -INFINITY);
  EXPECT_EQ(one.ln_median.hi, INFINITY);
}

// Its coverage is distribution-free: exponential samples (far from log-normal) of n = 8 and 10,
// censored at the 60% quantile, the true median ln 2 inside 95% or more of the time, each side
// missing <= 2.5%. The exact miss rates uncensored are 1/256 = 0.39% (n = 8) and 11/1024 =
// 1.07% (n = 10) per side, censoring only lowers them; over 4000 draws a rate of 2.5% has an
// sd of 0.25%, so the bound is >= 5.7 sd above either.
TEST(MedianOrderInterval, CoversAnyContinuousDistribution) {
  Random rng(20261216);
  for (int n : {8, 10}) {
    long low = 0, high = 0;
    const int draws = 4000;
    const double limit = -std::log(0.4);  // exponential 60% quantile
    for (int k = 0; k < draws; ++k) {
      std::vector<double> y(n);
      std::vector<bool> c(n);
      for (int i = 0; i < n; ++i) {
        const double x = -std::log(1 - rng.uniform());
        c[i] = x > limit;
        y[i] = std::log(std::min(x, limit));
      }
      const MedianLife m = median_order_interval(y, c);
      low += m.ln_median.lo > std::log(std::log(2.0)) ? 1 : 0;
      high += m.ln_median.hi < std::log(std::log(2.0)) ? 1 : 0;
    }
    EXPECT_LE(double(low) / draws, 0.025) << "n " << n;
    EXPECT_LE(double(high) / draws, 0.025) << "n " << n;
    EXPECT_GT(low, 0) << "n " << n;  // the lower edge is not trivially -inf
  }
}

// ln N_L = (ln a - ln CSR)/b + u_packing + e: each of 60 packings at four CSR levels, the
// packing effect (sd 0.8) shared across levels as common random numbers make it.
struct CurveData {
  std::vector<double> csr, N;
  std::vector<bool> censored;
  std::vector<long> packing;
};
CurveData draw_curve(Random& rng, double a, double b, double tau, double sigma, double limit, int packings) {
  CurveData d;
  for (int k = 0; k < packings; ++k) {
    const double u = rng.normal(0, tau);
    for (double s : {0.15, 0.18, 0.22, 0.27}) {
      const double lnN = (std::log(a) - std::log(s)) / b + u + rng.normal(0, sigma);
      d.csr.push_back(s);
      d.censored.push_back(lnN > std::log(limit));
      d.N.push_back(std::exp(std::min(lnN, std::log(limit))));
      d.packing.push_back(k);
    }
  }
  return d;
}

TEST(ResistanceCurve, RecoversKnownAAndBWithAMostlyCensoredLevel) {
  // a = 0.40, b = 0.22, cycle limit 60: the lowest CSR (median N_L 86) is about two thirds
  // censored, the next about a third.
  const double a = 0.40, b = 0.22, tau = 0.8, sigma = 0.35;
  Random rng(11);
  const CurveData d = draw_curve(rng, a, b, tau, sigma, 60, 60);
  long low = 0, low_censored = 0;
  for (std::size_t i = 0; i < d.csr.size(); ++i)
    if (d.csr[i] == 0.15) ++low, low_censored += d.censored[i] ? 1 : 0;
  EXPECT_GT(2 * low_censored, low);  // more than half censored at the lowest level
  const MixedCurve c = fit_mixed_resistance_curve(d.csr, d.N, d.censored, d.packing);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.levels, 4);
  EXPECT_LT(c.b.lo, b);
  EXPECT_GT(c.b.hi, b);
  EXPECT_LT(c.a.lo, a);
  EXPECT_GT(c.a.hi, a);
  const double crr15 = a * std::pow(15.0, -b);
  EXPECT_LT(c.crr15.lo, crr15);
  EXPECT_GT(c.crr15.hi, crr15);
  EXPECT_FALSE(c.crr15_extrapolated);
  EXPECT_LT(c.b.hi - c.b.lo, 0.05);  // the within-packing pairing pins b down
  // The two scatters are told apart: sd of an estimate of tau from 60 packings ~ tau/sqrt(120).
  EXPECT_NEAR(c.tau, tau, 0.25);
  EXPECT_NEAR(c.sigma, sigma, 0.07);
}

TEST(ResistanceCurve, FlagsExtrapolatedCrr15) {
  // All N_L between 40 and 300: 15 lies outside, CRR15 is an extrapolation.
  const std::vector<double> csr = {0.10, 0.10, 0.12, 0.12, 0.14, 0.14};
  const std::vector<double> N = {300, 250, 110, 90, 45, 40};
  const std::vector<long> packing = {0, 1, 0, 1, 0, 1};
  const MixedCurve c = fit_mixed_resistance_curve(csr, N, std::vector<bool>(6, false), packing);
  ASSERT_TRUE(c.ok);
  EXPECT_TRUE(c.crr15_extrapolated);
}

TEST(TwoStage, SteinCount) {
  // s0 = 0.5, h = 0.2, n0 = 5: t(0.975, 4) = 2.776445 -> ceil((2.776445*0.5/0.2)^2) = 49.
  EXPECT_EQ(stein_replicas(0.5, 5, 0.2, 100), 49);
  EXPECT_EQ(stein_replicas(0.5, 5, 0.2, 20), 20);   // the cap
  EXPECT_EQ(stein_replicas(0.05, 5, 0.2, 100), 5);  // never fewer than the pilots
}

}  // namespace
}  // namespace liq::stats
