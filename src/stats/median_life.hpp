#pragma once
// One condition's median N_L, as the study summary reports it (ensemble/summary.cpp) and the
// coverage study measures it (stats/coverage.cpp): one function, so the coverage shown is the
// coverage of what users read.
// * At least two liquefied replicas with a finite fit: the log-normal interval of
//   censored_lognormal.hpp ("t" without censoring, "censored_profile" with it).
// * Otherwise ("order_statistics"): the distribution-free interval of the median from order
//   statistics (Thompson 1936; Hahn & Meeker 1991, section 5.2): [X_(k), X_(n-k+1)] with k the
//   largest integer such that P(Binomial(n, 1/2) <= k - 1) <= (1 - level)/2, so each side
//   misses with probability <= (1 - level)/2 for any continuous distribution. A censored
//   replica only bounds its N_L from below, so the lower edge is the k-th smallest observed
//   value (never above the true X_(k)) and the upper edge the (n-k+1)-th smallest liquefied
//   one (+inf when fewer liquefied): conservative. The guarantee is unconditional (over all
//   samples); given that fewer than two liquefied (when this interval is used) a side can miss
//   more often: bench/coverage reports it per cell. When no k exists
//   (n <= 5 at 95%) the lower edge is -inf (N_L 0): four replicas cannot bound a median at
//   95% without a distributional assumption, and the interval says so.
//   The point estimate is the sample median when it is observed (the middle order statistics
//   liquefied, none above a limit), otherwise NaN; `median_above_limit` when more than half
//   reached their limit (the sample median is then above the lowest limit).
#include <string>
#include <vector>

#include "stats/censored_lognormal.hpp"
#include "stats/intervals.hpp"

namespace liq::stats {

struct MedianLife {
  std::string method;               // "t" | "censored_profile" | "order_statistics"
  Interval ln_median;               // on ln N_L; estimate NaN when not observed; edges may be +-inf
  bool median_above_limit = false;  // order_statistics: more than half the replicas censored
  LogMedianInterval fit;            // the log-normal fit (fit.ok false under order_statistics)
};

// y: ln N_L of each replica; censored[i]: the replica reached its cycle limit y[i].
MedianLife median_life(const std::vector<double>& y, const std::vector<bool>& censored, double level = 0.95);

// The order-statistic interval alone (any number liquefied), exposed for tests.
MedianLife median_order_interval(const std::vector<double>& y, const std::vector<bool>& censored,
                                 double level = 0.95);

}  // namespace liq::stats
