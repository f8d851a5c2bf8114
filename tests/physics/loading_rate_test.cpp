// Loading-rate independence (issue 3, acceptance 8, second half): halving the loading rate
// (the simulated period T_sim = periods_T1 * T_1, from 20 to 40 specimen periods) must move the
// median N_L of the quick configuration by less than the 95% confidence interval of that
// median over seeds: the time scaling of DESIGN.md section 4 claims the test is quasi-static.
// With n = 6 seeds the distribution-free CI of the median is [min, max] of the sample
// (order statistics: coverage 1 - 2 * 0.5^6 = 96.9%); its width is the one compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

struct Sample {
  double median = 0, lo = 0, hi = 0;
};

Sample cycles_over_seeds(double periods) {
  std::vector<double> n;
  for (long seed = 1; seed <= 6; ++seed) {
    // A 20-cycle limit (the config's is 40): a replica outlasting it enters as 20, a lower
    // bound that keeps the median and narrows the interval, so the test only gets stricter.
    const auto r = run_quiet(quick_spec({"specimen.seed=" + std::to_string(seed),
                                         "time_scaling.periods_T1=" + std::to_string(periods),
                                         "loading.cycles=20"}));
    EXPECT_EQ(r.status, "ok") << r.reason;
    n.push_back(r.N_L);  // censored replicas carry the cycle limit (a lower bound)
    std::printf("periods_T1 %.0f seed %ld: N_L %.2f%s, clock_min %.2f\n", periods, seed, r.N_L,
                r.censored ? " censored" : "", r.clock_min);
  }
  std::sort(n.begin(), n.end());
  return {0.5 * (n[2] + n[3]), n.front(), n.back()};
}

TEST(LoadingRate, HalvingTheRateMovesTheMedianLessThanItsConfidenceInterval) {
  const Sample fast = cycles_over_seeds(20), slow = cycles_over_seeds(40);
  std::printf("median N_L: %.2f [%.2f, %.2f] at 20 T_1, %.2f [%.2f, %.2f] at 40 T_1\n", fast.median,
              fast.lo, fast.hi, slow.median, slow.lo, slow.hi);
  const double ci = std::min(fast.hi - fast.lo, slow.hi - slow.lo);
  EXPECT_LT(std::abs(slow.median - fast.median), ci);
  // And each median lies inside the other rate's interval.
  EXPECT_GE(slow.median, fast.lo);
  EXPECT_LE(slow.median, fast.hi);
  EXPECT_GE(fast.median, slow.lo);
  EXPECT_LE(fast.median, slow.hi);
}

}  // namespace
}  // namespace liq::test
