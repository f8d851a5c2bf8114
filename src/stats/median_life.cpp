#include "stats/median_life.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace liq::stats {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

MedianLife median_order_interval(const std::vector<double>& y, const std::vector<bool>& censored, double level) {
  MedianLife m;
  m.method = "order_statistics";
  m.fit.method = "none";
  const long n = long(y.size());
  std::vector<double> all = y, events;
  double first_limit = kInf;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (censored[i])
      first_limit = std::min(first_limit, y[i]);
    else
      events.push_back(y[i]);
  }
  std::sort(all.begin(), all.end());
  std::sort(events.begin(), events.end());
  const double tail = 0.5 * (1 - level);
  long k = 0;  // the largest k with P(Bin(n, 1/2) <= k - 1) <= tail
  while (k + 1 <= n / 2 && gsl_cdf_binomial_P(unsigned(k), 0.5, unsigned(n)) <= tail) ++k;
  m.ln_median.lo = k >= 1 ? all[std::size_t(k - 1)] : -kInf;
  const long upper_rank = n - k + 1;  // 1-based; > n means none
  m.ln_median.hi = k >= 1 && upper_rank <= long(events.size()) ? events[std::size_t(upper_rank - 1)] : kInf;
  // The sample median is observed when its order statistics are liquefied values below every limit.
  long below = 0;
  while (below < long(events.size()) && events[std::size_t(below)] <= first_limit) ++below;
  const long need = n / 2 + 1;  // rank of the upper middle order statistic
  if (n > 0 && below >= need) {
    m.ln_median.estimate = n % 2 ? events[std::size_t(n / 2)] : 0.5 * (events[std::size_t(n / 2 - 1)] + events[std::size_t(n / 2)]);
  } else {
    m.ln_median.estimate = kNaN;
    m.median_above_limit = 2 * (n - long(events.size())) > n;
  }
  return m;
}

MedianLife median_life(const std::vector<double>& y, const std::vector<bool>& censored, double level) {
  const LogMedianInterval fit = censored_lognormal_interval(y, censored, level);
  if (!fit.ok) return median_order_interval(y, censored, level);
  MedianLife m;
  m.fit = fit;
  m.ln_median = fit.mu;
  m.method = fit.method == "t" ? "t" : "censored_profile";
  return m;
}

}  // namespace liq::stats
