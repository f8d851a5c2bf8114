#include "stats/intervals.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <limits>

namespace liq::stats {

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? std::numeric_limits<double>::quiet_NaN() : s / double(x.size());
}

double sample_sd(const std::vector<double>& x) {
  if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / double(x.size() - 1));
}

double t_quantile(double level, double df) { return gsl_cdf_tdist_Pinv(0.5 + 0.5 * level, df); }
double z_quantile(double level) { return gsl_cdf_ugaussian_Pinv(0.5 + 0.5 * level); }

Interval unbounded(double estimate) {
  const double inf = std::numeric_limits<double>::infinity();
  return {estimate, -inf, inf};
}

Interval t_interval(const std::vector<double>& x, double level) {
  Interval r;
  r.estimate = mean(x);
  if (x.size() < 2) return unbounded(r.estimate);
  const double h = t_quantile(level, double(x.size() - 1)) * sample_sd(x) / std::sqrt(double(x.size()));
  r.lo = r.estimate - h;
  r.hi = r.estimate + h;
  return r;
}

Interval wilson_interval(long successes, long n, double level) {
  Interval r;
  if (n <= 0) return {std::numeric_limits<double>::quiet_NaN(), 0, 1};
  const double z = z_quantile(level), p = double(successes) / double(n), nn = double(n);
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z / (1 + z * z / nn) * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  r.estimate = p;
  r.lo = std::max(0.0, centre - half);
  r.hi = std::min(1.0, centre + half);
  return r;
}

}  // namespace liq::stats
