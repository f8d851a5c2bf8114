// Loading-rate effect (issue 3, acceptance 8, second half; issue 11, item 6), paired.
//
// What it claims: in the quick configuration (periodic, 600 spheres, Dr 0.4, two-way CSR 0.175,
// auto criterion), halving the loading rate - the simulated period T_sim = periods_T1 * T_1 from
// 20 to 40 specimen periods - changes ln N_L by less than half the between-packing standard
// deviation of ln N_L, with 95% confidence. That is the scale on which time scaling would
// matter: the ensemble's answer is a distribution over packings, so a rate effect small against
// the packing-to-packing scatter is not what the ensemble measures. It does not claim the rate
// effect is zero, nor that 20 T_1 is converged (another issue measures the converged rate).
//
// How: the same packings (seeds 1-kSeeds) at both rates; per seed d = ln N_L(40) - ln N_L(20);
// the mean of d with its t-interval over the usable pairs (t quantile of n - 1 degrees of
// freedom). The yardstick s_b is the sd over seeds of the pair mean (ln N_L(20) + ln N_L(40))/2
// (the between-packing sd, with the rate noise halved; independent of d's mean; taken over the
// usable pairs only, which leaves out the most resistant packings and so makes it smaller and
// the test stricter). Why s_b/2: the project's studies run 3-8 packings per condition, so the
// 95% interval of their mean ln N_L is at least t_7 s_b/sqrt(8) = 0.84 s_b wide on each side;
// a rate effect below s_b/2 is below what any of them resolves. Pairs are handled explicitly
// and printed:
//  - a replica that met the criterion before the first load reversal (flow_first_load) is not a
//    cyclic count: its pair is excluded;
//  - a pair with both replicas censored (no liquefaction by kCycleLimit) carries no rate
//    information: excluded (it does not enter s_b either);
//  - a pair with one censored replica has only a bound, |d| >= ln(limit/N_L of the other):
//    excluded from the mean, and the test fails if that bound alone exceeds the tolerance s_b/2
//    (a rate effect larger than claimed, seen in one packing).
// At least 4 usable pairs are required. Cost ~255 s (seeds 2 and 3 outlast 12 cycles at both).
// Measured here: d = -0.24, -0.09, -0.11, -0.04 (seeds 1, 4, 5, 6), mean -0.12, 95% interval
// [-0.26, +0.02] against s_b/2 = 0.59. Every pair moves the same way, and a first run over 8
// seeds with a 15-cycle limit (6 pairs) gave -0.185 [-0.364, -0.007]: at 40 T_1 the quick
// specimen liquefies ~15% sooner, a real rate effect at 20 T_1, small against the packings'
// scatter, which is all this test claims. The slow arm ran 1.77-2.00x the simulated time per
// cycle of the fast one (2026-12-16). With T_1 measured 4x too short (the one-way travel time
// H/c for the quarter-wave period 4H/c) the inertial clock governs both arms: d shrinks to
// -0.05 and would pass, but the ratio falls to 1.07-1.68 and 4 of 6 seeds fail it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "stats/intervals.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

constexpr long kSeeds = 6;
constexpr long kCycleLimit = 12;

struct Outcome {
  double N = 0;
  bool censored = false, flow = false;
  double period = 0;  // simulated time per load cycle over the test (s): T_sim, or more where the clock slowed
};

Outcome replica(long seed, double periods) {
  const auto r = run_quiet(quick_spec({"specimen.seed=" + std::to_string(seed),
                                       "time_scaling.periods_T1=" + std::to_string(periods),
                                       "loading.cycles=" + std::to_string(kCycleLimit),
                                       // the packings this test's pairs were counted on
                                       "specimen.preparation=friction"}));
  EXPECT_EQ(r.status, "ok") << r.reason;
  const double period = r.series.empty() ? 0.0 : r.series.back().sim_time / r.series.back().cycle;
  std::printf("  periods_T1 %.0f seed %ld: N_L %.2f%s%s, clock_min %.2f, %.4g s simulated per cycle, %.0f s\n",
              periods, seed, r.N_L, r.censored ? " censored" : "", r.flow_first_load ? " flow_first_load" : "",
              r.clock_min, period, r.wall_seconds);
  return {r.N_L, r.censored, r.flow_first_load, period};
}

TEST(LoadingRate, HalvingTheRateMovesLnNLessThanHalfThePackingScatter) {
  std::vector<double> d, level, bounds;
  int flow = 0, both_censored = 0;
  for (long seed = 1; seed <= kSeeds; ++seed) {
    const Outcome fast = replica(seed, 20), slow = replica(seed, 40);
    // The comparison is a halving of the rate only if the slow arm ran slower: where the
    // inertial clock governs both arms (a T_1 measured too short, a periods_T1 that reaches
    // nothing), the two run alike and a small d would say nothing. 1.5: the clock may slow the
    // fast arm near liquefaction, but not to within a third of the slow one.
    if (!fast.flow && !slow.flow) {
      const double ratio = slow.period / fast.period;
      std::printf("seed %ld: simulated time per cycle, slow / fast = %.2f\n", seed, ratio);
      EXPECT_GT(ratio, 1.5) << "seed " << seed << ": the slow arm did not run at a lower rate";
    }
    if (fast.flow || slow.flow) {
      ++flow;
      std::printf("seed %ld: excluded (flow on first loading)\n", seed);
    } else if (fast.censored && slow.censored) {
      ++both_censored;
      std::printf("seed %ld: excluded (both censored at %ld cycles)\n", seed, kCycleLimit);
    } else if (fast.censored || slow.censored) {
      const double b = std::log(double(kCycleLimit) / (fast.censored ? slow.N : fast.N));
      bounds.push_back(b);
      std::printf("seed %ld: censored at %s only: |d| >= %.3f\n", seed, fast.censored ? "20 T_1" : "40 T_1", b);
    } else {
      d.push_back(std::log(slow.N / fast.N));
      level.push_back(0.5 * (std::log(slow.N) + std::log(fast.N)));
      std::printf("seed %ld: d = ln(N_40/N_20) = %+.3f\n", seed, d.back());
    }
  }
  const int n = int(d.size());
  std::printf("%d usable pairs; excluded: %d with flow on first loading, %d both censored, %zu one censored\n",
              n, flow, both_censored, bounds.size());
  ASSERT_GE(n, 4) << "too few usable pairs for a t-interval";
  const double dbar = stats::mean(d), half = stats::t_quantile(0.95, n - 1) * stats::sample_sd(d) / std::sqrt(double(n));
  const double s_b = stats::sample_sd(level);
  std::printf("mean paired ln(N_L(40)/N_L(20)) = %+.3f, 95%% t-interval [%+.3f, %+.3f]; sd of the paired "
              "differences %.3f; between-packing sd of ln N_L %.3f; tolerance s_b/2 = %.3f\n",
              dbar, dbar - half, dbar + half, stats::sample_sd(d), s_b, 0.5 * s_b);
  EXPECT_LT(dbar + half, 0.5 * s_b);
  EXPECT_GT(dbar - half, -0.5 * s_b);
  for (double b : bounds) EXPECT_LT(b, 0.5 * s_b) << "a one-censored pair bounds |d| above the tolerance";
}

}  // namespace
}  // namespace liq::test
