#include "stats/kaplan_meier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "stats/intervals.hpp"

namespace liq::stats {

KaplanMeier kaplan_meier(const std::vector<double>& times, const std::vector<bool>& event, double level) {
  KaplanMeier km;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  km.median = km.median_lo = km.median_hi = nan;
  std::vector<std::size_t> order(times.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return times[a] < times[b]; });
  const double z = z_quantile(level);
  double S = 1, greenwood = 0;
  long at_risk = long(times.size());
  for (std::size_t i = 0; i < order.size();) {
    const double t = times[order[i]];
    long d = 0, leaving = 0;
    for (; i < order.size() && times[order[i]] == t; ++i, ++leaving) d += event[order[i]] ? 1 : 0;
    if (d > 0) {
      S *= 1.0 - double(d) / double(at_risk);
      if (at_risk > d) greenwood += double(d) / (double(at_risk) * double(at_risk - d));
      KaplanMeierStep s;
      s.time = t;
      s.at_risk = at_risk;
      s.events = d;
      s.survival = S;
      s.se = S * std::sqrt(greenwood);
      if (S > 0) {
        const double w = z * std::sqrt(greenwood);  // band on log S
        s.lo = S * std::exp(-w);
        s.hi = std::min(1.0, S * std::exp(w));
      } else {
        s.lo = s.hi = 0;
      }
      km.steps.push_back(s);
    }
    at_risk -= leaving;
  }
  for (const auto& s : km.steps) {
    if (std::isnan(km.median) && s.survival <= 0.5) km.median = s.time;
    if (std::isnan(km.median_lo) && s.lo <= 0.5) km.median_lo = s.time;
    if (std::isnan(km.median_hi) && s.hi <= 0.5) km.median_hi = s.time;
  }
  return km;
}

}  // namespace liq::stats
