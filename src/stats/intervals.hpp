#pragma once
// Closed-form confidence intervals: Student's t on a mean, Wilson on a proportion.
#include <vector>

namespace liq::stats {

struct Interval {
  double estimate = 0, lo = 0, hi = 0;
};

// No information on the spread (n < 2): the interval is the whole line.
Interval unbounded(double estimate);
// t-interval on the mean of `x` (needs n >= 2; n = 1 gives an infinite interval).
Interval t_interval(const std::vector<double>& x, double level = 0.95);
// Two-sided Student t quantile with `df` degrees of freedom: P(|T| <= q) = level.
double t_quantile(double level, double df);
// Standard normal two-sided quantile.
double z_quantile(double level);
// Wilson score interval on the proportion successes/n (Wilson 1927; Newcombe 1998, method 3).
Interval wilson_interval(long successes, long n, double level = 0.95);

double mean(const std::vector<double>& x);
double sample_sd(const std::vector<double>& x);  // n - 1 in the denominator

}  // namespace liq::stats
