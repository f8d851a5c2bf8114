#pragma once
// A study's statistics (DESIGN.md section 5), computed from its replicas in canonical order,
// so the same replicas give the same summary on any rank count and after any resume.
//   per condition: counts (flow on first loading apart: not a cyclic count, kept out of N_L);
//     N_L on the log scale (t-interval without censoring, the calibrated profile-likelihood
//     interval of the censored log-normal with censoring, the sample median with its
//     distribution-free order-statistic interval with fewer than two liquefied), a
//     bootstrap interval and the Kaplan-Meier median beside it, a goodness-of-fit p-value of the
//     log-normal, the proportion liquefied (Wilson), peak ru, and fabric/energy measures at
//     N/N_L = 0, 0.25, 0.5, 0.75, 1 sampled at the load peaks;
//   across conditions: the cyclic resistance curve per group (equal static shear ratio,
//     waveform, Dr, f and every other factor; >= 3 CSR levels; train and seismic never pooled)
//     as a censored mixed model with a packing random effect (the packings recur at every
//     level), and the main effect of each factor on ln N_L on distinct replicas, paired by
//     packing ("not identifiable" when the factor changes no resolved input).
// Every value that does not apply is NaN with the reason in `why`, written as the dataset's
// nan_reason attribute.
#include <string>
#include <vector>

#include "ensemble/plan.hpp"
#include "lab/replica.hpp"
#include "stats/intervals.hpp"

namespace liq::ensemble {

struct Estimate {
  double value, lo, hi;  // NaN where there is none; +-inf: an unbounded side
  std::string why;       // why the value is NaN ("" where it is a number)
  Estimate();
  static Estimate none(std::string why);
};

Estimate estimate_of(const stats::Interval& i);

inline constexpr double kLifeFractions[5] = {0, 0.25, 0.5, 0.75, 1};
// The record fields summarised at fixed fractions of life (names of lab::state_fields()).
const std::vector<std::string>& life_fields();

struct ConditionSummary {
  long n = 0, liquefied = 0, censored = 0, failed = 0;
  long flow_first_load = 0;  // liquefied before the first load reversal (among `liquefied`)
  long limit = 0;            // cycle limit
  // t | censored_profile | order_statistics (fewer than 2 liquefied) | no_data | monotonic
  std::string method;
  Estimate N_L;        // geometric mean (t, censored_profile) or sample median (order_statistics), 95% CI
  Estimate N_L_boot;   // percentile bootstrap interval on the same estimator
  Estimate km_median;  // Kaplan-Meier median with the Brookmeyer-Crowley interval
  Estimate gof_p;      // p-value of the log-normal's goodness of fit (value only)
  Estimate liquefied_fraction;  // Wilson, cyclic replicas (flow on first loading excluded)
  Estimate flow_fraction;       // Wilson: the share of ok replicas that flowed on first loading
  Estimate ru_peak;
  Estimate peak_q;     // monotonic tests, Pa
  long curve = -1;     // index into StudySummary::curves
  std::vector<std::vector<Estimate>> life;  // [life_fields()][kLifeFractions], over liquefied replicas
  std::vector<std::string> failures;        // "id: reason"
};

struct CurveSummary {
  std::string group;  // the descriptors the group shares
  std::vector<long> conditions;
  long replicas = 0, packings = 0, levels = 0, flow_first_load = 0;
  bool fitted = false, crr15_extrapolated = false;
  Estimate a, b, crr15;
  double tau = 0, sigma = 0;  // between-packing and within-packing sd of ln N_L
  std::string why;            // why it was not fitted
  std::vector<double> band_N;     // the fitted curve's 95% band (stats::MixedCurve::band)
  std::vector<Estimate> band;     // CSR at band_N, with its interval
};

struct EffectSummary {
  std::string factor, level, base;  // level vs base level; for a sampled parameter level = "slope"
  Estimate change;                  // mean paired change of ln N_L (or slope per unit)
  long pairs = 0, censored_pairs = 0, packings = 0;
  long identical = 0;  // pairs that are one replica (the factor changed no resolved input)
  bool identifiable = true;
};

struct StudySummary {
  std::vector<ConditionSummary> conditions;
  std::vector<CurveSummary> curves;
  std::vector<EffectSummary> effects;
};

// results[c][k]: the k-th replica (packing k) of condition c (canonical order); ids[c][k] its id.
StudySummary summarize(const StudyPlan& plan, const std::vector<std::vector<lab::ReplicaResult>>& results,
                       const std::vector<std::vector<std::string>>& ids);

// The cyclic replicas that enter N_L: ok, and not flow on first loading.
bool enters_N_L(const lab::ReplicaResult& r);

}  // namespace liq::ensemble
