#pragma once
// Particle sizes from a grading curve (percent passing by mass against size), given as a sieve
// table or as D10, Cu = D60/D10 and Cc = D30^2/(D10 D60). Between points the curve is linear in
// log(size); beyond the first and last points it continues with the slope of the end segment
// (clamped at 0% and 100%). Sampling draws diameters by mass and converts to counts (a number
// of particles proportional to mass fraction / d^3), then multiplies sizes by a scale factor:
// the paper scales sizes up and keeps the curve's shape.
#include <vector>

#include "io/replica_spec.hpp"
#include "stats/random.hpp"

namespace liq::lab {

class GradingCurve {
 public:
  GradingCurve(const io::GradingSpec& spec, double scale);
  double size_at(double percent_passing) const;  // m, scaled
  double d50() const { return size_at(50); }
  double d_min() const { return size_at(0); }
  double d_max() const { return size_at(100); }
  // n particle radii (m), by number, reproducible for a seed.
  std::vector<double> sample_radii(std::size_t n, stats::Random& rng) const;
  double mean_volume() const;  // m3, expected volume of one particle

 private:
  std::vector<double> log_d_, percent_;  // increasing, from 0% to 100%
  double scale_;
};

}  // namespace liq::lab
