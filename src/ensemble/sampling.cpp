#include "ensemble/sampling.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

#include <cmath>
#include <numeric>

#include "stats/random.hpp"

namespace liq::ensemble {

double quantile(const io::Distribution& d, double u) {
  if (d.kind == "uniform") return d.a + u * (d.b - d.a);
  // Normal in x (normal) or in ln x (lognormal), truncated to [min, max].
  const bool log = d.kind == "lognormal";
  const double mu = log ? std::log(d.a) : d.a, sd = d.b;
  auto cdf = [&](double x) {
    if (log) x = x > 0 ? std::log(x) : -INFINITY;
    return std::isinf(x) ? (x > 0 ? 1.0 : 0.0) : gsl_cdf_gaussian_P(x - mu, sd);
  };
  const double lo = cdf(d.min), hi = cdf(d.max);
  const double x = mu + gsl_cdf_gaussian_Pinv(lo + u * (hi - lo), sd);
  const double v = log ? std::exp(x) : x;
  return std::min(std::max(v, d.min), d.max);  // rounding at the truncation points
}

std::vector<std::vector<double>> draw_samples(const std::string& design, long n,
                                              const std::vector<io::SampledParameter>& parameters,
                                              std::uint64_t seed) {
  stats::Random rng(seed);
  const std::size_t m = parameters.size();
  std::vector<std::vector<double>> out(n, std::vector<double>(m));
  for (std::size_t j = 0; j < m; ++j) {
    std::vector<long> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    if (design == "latin_hypercube") gsl_ran_shuffle(rng.get(), strata.data(), n, sizeof(long));
    for (long i = 0; i < n; ++i) {
      // u strictly inside (0, 1): GSL's uniform is [0, 1); the inverse CDF needs an open interval.
      const double w = gsl_rng_uniform_pos(rng.get());
      const double u = design == "latin_hypercube" ? (double(strata[i]) + w) / double(n) : w;
      out[i][j] = quantile(parameters[j].distribution, u);
    }
  }
  return out;
}

}  // namespace liq::ensemble
