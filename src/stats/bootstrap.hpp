#pragma once
// Percentile bootstrap interval on the mean (of log N_L, say): resamples drawn from a seeded
// stream, so a summary is the same on every run and rank count.
#include <cstdint>
#include <vector>

#include "stats/intervals.hpp"

namespace liq::stats {

Interval bootstrap_mean_interval(const std::vector<double>& x, std::uint64_t seed,
                                 int resamples = 2000, double level = 0.95);

}  // namespace liq::stats
