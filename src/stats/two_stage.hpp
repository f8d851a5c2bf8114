#pragma once
// Stein's two-stage rule for a precision target (DESIGN.md section 5): after n0 pilot
// replicas (in canonical order) with sample sd s0 of ln N_L, a condition gets
//   n = max(n0, ceil((t_{0.975, n0-1} * s0 / h)^2))
// replicas in all, capped; h is the target 95% half-width on ln N_L. The count depends only on
// the pilots, never on the order in which replicas finish.
#include <algorithm>
#include <cmath>

#include "stats/intervals.hpp"

namespace liq::stats {

inline long stein_replicas(double s0, long n0, double half_width, long cap, double level = 0.95) {
  if (!(s0 > 0) || n0 < 2) return std::min(n0, cap);
  const double t = t_quantile(level, double(n0 - 1));
  const double n = std::ceil((t * s0 / half_width) * (t * s0 / half_width));
  return std::min(cap, std::max(n0, long(std::min(n, 1e9))));
}

}  // namespace liq::stats
