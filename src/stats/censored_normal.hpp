#pragma once
// Maximum-likelihood fit of a normal linear model to right-censored responses (Tobit-type):
//   y_i = x_i . beta + sigma * eps_i,  eps ~ N(0, 1),
// where a censored y_i only says the response exceeds y_i. With y = ln N_L this is the
// censored log-normal model: x = [1] gives the condition's log-median N_L; x = [1, ln CSR] the
// cyclic resistance regression. Replicas that reached the cycle limit enter as censored,
// never as liquefied at the limit and never dropped.
#include <vector>

namespace liq::stats {

struct CensoredFit {
  bool ok = false;         // false: no finite MLE (fewer than 2 uncensored, or all censored)
  std::vector<double> beta;
  double sigma = 0;
  // Covariance of (beta..., ln sigma) from the observed information (inverse Hessian).
  std::vector<std::vector<double>> cov;
  double log_likelihood = 0;
  int iterations = 0;
};

// rows: one covariate vector per observation (all the same length p >= 1).
CensoredFit fit_censored_normal(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                                const std::vector<bool>& censored);

}  // namespace liq::stats
