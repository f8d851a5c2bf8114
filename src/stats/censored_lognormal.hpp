#pragma once
// Interval for one condition's log-median N_L from n replicas, some right-censored:
//   y_i = ln N_L,i ~ N(mu, sigma^2), a censored y_i only saying ln N_L > y_i,
// so exp(mu) is the median N_L.
// * Nothing censored: Student's t interval (stats::t_interval, exactly).
// * Censored: the profile-likelihood interval of the censored normal MLE,
//     { mu : 2 (l(mu_hat, sigma_hat) - max_sigma l(mu, sigma)) <= (nu + 1) ln(1 + t_nu^2 / nu) },
//   t_nu the two-sided Student quantile. Uncensored, the deviance is exactly
//   n ln(1 + T^2/(n - 1)), T the t statistic, so nu = n - 1 would give the t interval back.
//   With censoring nu = d - 1, d the liquefied (uncensored) count: a censored replica says
//   less about sigma than a liquefied one. Chosen by simulation (bench/coverage prints the
//   table: N(0,1) replicas censored at a fixed limit, n = 2..50, 10-70% censored, samples
//   with d >= 2): with nu = n - 1 the upper-tail misses reach 4-6% at 70% censoring for
//   n = 4-8 (coverage 94.0%, 6.0% above, at n = 4); with d - 1 each tail stays <= 3.5% for
//   n >= 4, at the price of ~97.5% coverage near 50% censoring, where the data say little
//   more than the fraction censored. n = 2-3 with most replicas censored under-cover either way: d >= 2
//   then selects the samples that happened to fall low.
// The profile is quasi-concave in mu (the log-likelihood is concave in (mu/sigma, 1/sigma),
// Olsen 1978, Econometrica 46:1211), so the confidence set is an interval. A side where the
// deviance stays below the threshold out to |mu - mu_hat| = 1e3 sigma_hat is unbounded
// (+-inf), never NaN; with d >= 2 the deviance grows like 2 d ln|mu|, so that is rare.
#include <string>
#include <vector>

#include "stats/intervals.hpp"

namespace liq::stats {

struct LogMedianInterval {
  bool ok = false;      // false: fewer than 2 liquefied replicas, or no finite MLE -> order statistics (median_life.hpp)
  Interval mu;          // on ln N_L (NaN when !ok)
  double sigma = 0;     // sample sd ("t") or the censored MLE's sigma ("profile")
  double df = 0;        // nu of the threshold
  int events = 0;       // uncensored replicas
  std::string method;   // "t" | "profile" | "none"
};

// y: ln N_L of each replica; censored[i]: the replica reached the cycle limit y[i].
LogMedianInterval censored_lognormal_interval(const std::vector<double>& y, const std::vector<bool>& censored,
                                              double level = 0.95);

// The profile interval with a given nu (the calibration above uses nu = d - 1); also the
// profile log-likelihood max_sigma l(mu, sigma). Exposed for tests and calibration studies.
LogMedianInterval censored_normal_profile_interval(const std::vector<double>& y, const std::vector<bool>& censored,
                                                   double df, double level = 0.95);
double censored_normal_profile_loglik(const std::vector<double>& y, const std::vector<bool>& censored, double mu);

// The censored normal MLE alone; log_likelihood is that of the ln N_L sample (normal density
// of a liquefied replica, upper tail of a censored one). ok = false without a finite maximum.
struct NormalMle {
  bool ok = false;
  double mu = 0, sigma = 0, log_likelihood = 0;
};
NormalMle censored_normal_mle(const std::vector<double>& y, const std::vector<bool>& censored);

// Profile deviance threshold (nu + 1) ln(1 + t_nu^2/nu): chi^2_1 quantile as nu -> inf.
double profile_threshold(double df, double level = 0.95);

}  // namespace liq::stats
