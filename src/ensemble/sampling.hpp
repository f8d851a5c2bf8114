#pragma once
// Sampling designs over a study's uncertain parameters: Latin hypercube (one draw in each of
// n equal-probability strata per parameter, strata paired by random permutations) or plain
// Monte Carlo, through each distribution's inverse CDF restricted to [F(min), F(max)], which
// truncates exactly. Draws come from a seeded stream: the same study gives the same samples.
#include <cstdint>
#include <vector>

#include "io/study_spec.hpp"

namespace liq::ensemble {

// samples[i][j]: sample i of parameter j.
std::vector<std::vector<double>> draw_samples(const std::string& design, long n,
                                              const std::vector<io::SampledParameter>& parameters,
                                              std::uint64_t seed);

// The inverse CDF of a (truncated) distribution at u in (0, 1).
double quantile(const io::Distribution& d, double u);

}  // namespace liq::ensemble
