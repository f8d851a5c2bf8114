#pragma once
// Kaplan-Meier survival estimate for right-censored cycle counts (a replica that reached the
// cycle limit without liquefying "survived" it), Greenwood variances, and the median with the
// Brookmeyer-Crowley interval from the log-transformed pointwise bands (R survfit's default):
// lower = first time the band's lower edge reaches 0.5, upper = first time its upper edge does.
#include <vector>

namespace liq::stats {

struct KaplanMeierStep {
  double time = 0;
  long at_risk = 0, events = 0;
  double survival = 1, se = 0;  // S(t) after this time, Greenwood standard error
  double lo = 0, hi = 1;        // pointwise band
};

struct KaplanMeier {
  std::vector<KaplanMeierStep> steps;  // one per distinct event time
  // Median and its interval; NaN when the curve (or its band edge) never reaches 0.5.
  double median = 0, median_lo = 0, median_hi = 0;
};

// times[i] with event[i] = true (liquefied) or false (censored at times[i]).
KaplanMeier kaplan_meier(const std::vector<double>& times, const std::vector<bool>& event,
                         double level = 0.95);

}  // namespace liq::stats
