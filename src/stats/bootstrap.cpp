#include "stats/bootstrap.hpp"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <limits>

#include "stats/random.hpp"

namespace liq::stats {

Interval bootstrap_interval(std::size_t n, const std::function<double(const std::vector<std::size_t>&)>& statistic,
                            std::uint64_t seed, int resamples, double level) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Interval r{nan, nan, nan};
  Random rng(seed);
  std::vector<double> values;
  std::vector<std::size_t> idx(n);
  for (int b = 0; b < resamples; ++b) {
    for (auto& i : idx) i = gsl_rng_uniform_int(rng.get(), n);
    const double v = statistic(idx);
    if (std::isfinite(v)) values.push_back(v);
  }
  if (values.size() < 0.9 * resamples || values.empty()) return r;
  gsl_sort(values.data(), 1, values.size());
  r.lo = gsl_stats_quantile_from_sorted_data(values.data(), 1, values.size(), 0.5 - 0.5 * level);
  r.hi = gsl_stats_quantile_from_sorted_data(values.data(), 1, values.size(), 0.5 + 0.5 * level);
  return r;
}

Interval bootstrap_mean_interval(const std::vector<double>& x, std::uint64_t seed, int resamples,
                                 double level) {
  if (x.size() < 2) return unbounded(mean(x));
  Interval r = bootstrap_interval(
      x.size(),
      [&x](const std::vector<std::size_t>& idx) {
        double s = 0;
        for (std::size_t i : idx) s += x[i];
        return s / double(idx.size());
      },
      seed, resamples, level);
  r.estimate = mean(x);
  return r;
}

}  // namespace liq::stats
