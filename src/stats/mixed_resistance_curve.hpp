#pragma once
// The cyclic resistance curve CSR = a N_L^-b as a censored linear mixed model:
//   ln N_ij = alpha + beta ln CSR_ij + u_j + e_ij,  u_j ~ N(0, tau^2),  e_ij ~ N(0, sigma^2),
// j the packing (the same packings recur at every CSR level: common random numbers), N right-
// censored at the cycle limit; b = -1/beta, a = exp(-alpha/beta), CRR15 = exp((ln 15 - alpha)/beta).
// Fit by maximum marginal likelihood (stats/censored_mixed.hpp). Intervals are profile-
// likelihood intervals (Venzon & Moolgavkar 1988): b from beta's profile; ln CRR15 = c by
// fixing c (alpha = ln 15 - beta c) and maximising over the rest; ln a likewise with N = 1.
// Small-sample calibration: the deviance threshold (nu + 1) ln(1 + t_nu^2/nu). For an
// uncensored balanced design it gives beta's exact t interval with nu = N - J - 1 (N responses,
// J packings: beta is estimated within packings, its precision set by sigma), and the exact t
// interval on the mean at the design's centre with nu = J - 1 (set by tau); at other ln CSR = c
// the mean mixes the two and nu is Satterthwaite's (1946), computed at each c the profile
// tests. With censoring the counts are of liquefied responses, as for one condition
// (stats/censored_lognormal.hpp): nu_within = d - J_d - 1, nu_between = J_d - 1, d the
// liquefied responses, J_d the packings with one; with nu_within < 1 nothing separates sigma
// from tau (sigma -> 0 fits the liquefied responses exactly) and there is no curve. Chosen by
// the coverage study (bench/coverage: 4-12 packings, 0-50% censored): the chi^2_1 threshold
// under-covers (to 87% for CRR15 with 4 packings), counting censored responses in nu
// under-covers b at 50% censoring (90%); these counts hold every cell.
// An edge is unbounded (+inf; 0 for a lower edge of b, a or CRR15) where the profile does not
// reach the threshold: beta's interval reaching 0 makes b's upper edge +inf and opens CRR15's
// and a's intervals (Fieller's case); ln CRR15 and ln a are searched to +-10 of the estimate.
#include <string>
#include <vector>

#include "stats/intervals.hpp"

namespace liq::stats {

struct MixedCurve {
  bool ok = false;  // false: < 2 levels, nu_within < 1, no fit, or beta >= 0 (no resistance curve)
  double alpha = 0, beta = 0, tau = 0, sigma = 0, log_likelihood = 0;
  Interval a, b, crr15;
  double df_within = 0, df_crr15 = 0, df_a = 0;  // nu of beta's threshold; of the others' at the estimate
  bool crr15_extrapolated = false;  // N = 15 outside the observed range of N_L
  int levels = 0;                   // distinct CSR levels
  int packings = 0;
  std::string method;               // "profile" | "none"
  // With with_band, the curve's band: CSR at N_L = band_N[k] with the profile interval of
  // CRR15's kind (each N its own profile and threshold), on kBandPoints log-spaced N from half
  // the smallest liquefied N_L to twice the largest N_L (a censored one at its limit): what a
  // figure draws. Its pointwise coverage: bench/coverage (--band). It costs 13 profiles more
  // than the fit's own 3, so only the study summary asks for it.
  std::vector<double> band_N;
  std::vector<Interval> band;
};

constexpr int kBandPoints = 13;

MixedCurve fit_mixed_resistance_curve(const std::vector<double>& csr, const std::vector<double>& N,
                                      const std::vector<bool>& censored, const std::vector<long>& packing,
                                      double level = 0.95, bool with_band = false);

}  // namespace liq::stats
