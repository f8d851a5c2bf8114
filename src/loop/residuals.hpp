#pragma once
// From replica results to the loop's numbers (issue 16, item 1b): each condition's ln N_L
// estimate with its standard error, the covariance between conditions that share packings, and a
// candidate's change of ln N_L against the model without it on the same packings.
//
// A condition's estimate is the censored log-normal one of the study summary (ln of the median
// N_L: the t interval without censoring, the profile interval of the censored MLE with it;
// stats/censored_lognormal), its se the interval's half-width over the normal 97.5% quantile: a
// normal interval then is as wide as the t (or profile) one, so a spread measured on a few
// packings counts with its own uncertainty (2 packings: t_1 = 12.7, an se 6.5x the naive one). A replica that
// flowed on first loading is a prediction of N_L < 1/4 cycle and enters as the liquefied
// replica it is; a failed one is left out and counted. A condition with fewer than two
// liquefied replicas has no estimate and leaves the comparison (the loop says which).
// Conditions share packings (a packing's seed does not depend on the loading): their estimates
// correlate as the packings' ln N_L do, measured over the packings liquefied in both.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "lab/replica.hpp"

namespace liq::loop {

struct ConditionEstimate {
  bool ok = false;
  double ln_N = std::numeric_limits<double>::quiet_NaN();  // ln of the median N_L (cycles)
  double se = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = std::numeric_limits<double>::quiet_NaN();  // 95%, ln
  long n = 0, liquefied = 0, censored = 0, failed = 0, flow_first_load = 0;
  std::string method, why;
  std::vector<double> y;       // per packing, in packing order: ln N_L (NaN: failed)
  std::vector<bool> censored_at;  // per packing: N_L > the limit y
};

ConditionEstimate estimate_condition(const std::vector<lab::ReplicaResult>& replicas);

// The correlation of two estimates through their packings: Pearson's over the packings
// liquefied in both, 0 with fewer than 4 such packings.
double packing_correlation(const ConditionEstimate& a, const ConditionEstimate& b);

// The covariance of the estimates (se_c se_c' rho_cc'), made positive semi-definite.
Eigen::MatrixXd estimate_covariance(const std::vector<ConditionEstimate>& estimates);

// A candidate's change of ln N_L at one condition, (with - without), and its variance, paired by
// packing: se_w^2 + se_0^2 - 2 rho se_w se_0.
struct Change {
  double value = 0, variance = 0;
  bool ok = false;
};
Change paired_change(const ConditionEstimate& with, const ConditionEstimate& without);

}  // namespace liq::loop
