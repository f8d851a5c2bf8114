#include "stats/bootstrap.hpp"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <limits>

#include "stats/random.hpp"

namespace liq::stats {

Interval bootstrap_mean_interval(const std::vector<double>& x, std::uint64_t seed, int resamples,
                                 double level) {
  Interval r;
  r.estimate = mean(x);
  if (x.size() < 2) return unbounded(r.estimate);
  Random rng(seed);
  std::vector<double> means(resamples);
  const unsigned long n = x.size();
  for (double& m : means) {
    double s = 0;
    for (unsigned long k = 0; k < n; ++k) s += x[gsl_rng_uniform_int(rng.get(), n)];
    m = s / double(n);
  }
  gsl_sort(means.data(), 1, means.size());
  r.lo = gsl_stats_quantile_from_sorted_data(means.data(), 1, means.size(), 0.5 - 0.5 * level);
  r.hi = gsl_stats_quantile_from_sorted_data(means.data(), 1, means.size(), 0.5 + 0.5 * level);
  return r;
}

}  // namespace liq::stats
