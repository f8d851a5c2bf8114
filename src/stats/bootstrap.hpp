#pragma once
// Percentile bootstrap interval on the mean (of log N_L, say): resamples drawn from a seeded
// stream, so a summary is the same on every run and rank count.
#include <cstdint>
#include <functional>
#include <vector>

#include "stats/intervals.hpp"

namespace liq::stats {

// Percentile interval of any statistic of n observations: `statistic` gets the resampled
// indices and returns NaN where it has no value (a censored fit without two events); such
// resamples are skipped, and with more than 10% of them skipped the interval is NaN.
Interval bootstrap_interval(std::size_t n, const std::function<double(const std::vector<std::size_t>&)>& statistic,
                            std::uint64_t seed, int resamples = 2000, double level = 0.95);

Interval bootstrap_mean_interval(const std::vector<double>& x, std::uint64_t seed,
                                 int resamples = 2000, double level = 0.95);

}  // namespace liq::stats
