#pragma once
// A study's statistics (DESIGN.md section 5), computed from its replicas in canonical order,
// so the same replicas give the same summary on any rank count and after any resume.
//   per condition: counts; N_L on the log scale (t-interval without censoring, censored
//     log-normal MLE or Kaplan-Meier median with censoring, "N_L > limit" when the median lies
//     beyond the cycle limit), a bootstrap interval beside it, the proportion liquefied
//     (Wilson), peak ru, and fabric/energy measures at N/N_L = 0, 0.25, 0.5, 0.75, 1;
//   across conditions: the cyclic resistance curve per group (equal static shear ratio,
//     waveform, Dr, f and every other factor; >= 3 CSR levels; train and seismic never pooled)
//     and the main effect of each factor on ln N_L, paired by common packings.
#include <string>
#include <vector>

#include "ensemble/plan.hpp"
#include "lab/replica.hpp"
#include "stats/resistance_curve.hpp"

namespace liq::ensemble {

struct Estimate {
  double value, lo, hi;  // NaN where there is none
  Estimate();
};

Estimate estimate_of(const stats::Interval& i);

inline constexpr double kLifeFractions[5] = {0, 0.25, 0.5, 0.75, 1};
// The record fields summarised at fixed fractions of life (names as in the replica records).
const std::vector<std::string>& life_fields();

struct ConditionSummary {
  long n = 0, liquefied = 0, censored = 0, failed = 0;
  long limit = 0;      // cycle limit
  std::string method;  // t | censored_mle | kaplan_meier | above_limit | no_data | monotonic
  Estimate N_L;        // geometric mean (t, censored_mle) or median (kaplan_meier), 95% CI
  Estimate N_L_boot;   // percentile bootstrap interval on the same estimator
  Estimate km_median;  // Kaplan-Meier median (with censoring)
  Estimate liquefied_fraction;  // Wilson
  Estimate ru_peak;
  Estimate peak_q;     // monotonic tests, Pa
  long curve = -1;     // index into StudySummary::curves
  std::vector<std::vector<Estimate>> life;  // [life_fields()][kLifeFractions], over liquefied replicas
  std::vector<std::string> failures;        // "id: reason"
};

struct CurveSummary {
  std::string group;            // the descriptors the group shares
  std::vector<long> conditions;
  long replicas = 0;
  stats::ResistanceCurve fit;
};

struct EffectSummary {
  std::string factor, level, base;  // level vs base level; for a sampled parameter level = "slope"
  Estimate change;                  // mean paired change of ln N_L (or slope per unit)
  long pairs = 0, censored_pairs = 0;
};

struct StudySummary {
  std::vector<ConditionSummary> conditions;
  std::vector<CurveSummary> curves;
  std::vector<EffectSummary> effects;
};

// results[c][k]: the k-th replica of condition c (canonical order); ids[c][k] its id.
StudySummary summarize(const StudyPlan& plan, const std::vector<std::vector<lab::ReplicaResult>>& results,
                       const std::vector<std::vector<std::string>>& ids);

}  // namespace liq::ensemble
