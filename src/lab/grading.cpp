#include "lab/grading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace liq::lab {

GradingCurve::GradingCurve(const io::GradingSpec& spec, double scale) : scale_(scale) {
  std::vector<std::pair<double, double>> pts = spec.sieve;  // (size, percent)
  if (pts.empty()) {
    const double d60 = spec.cu * spec.d10, d30 = std::sqrt(spec.cc * spec.d10 * d60);
    pts = {{spec.d10, 10}, {d30, 30}, {d60, 60}};
  }
  std::sort(pts.begin(), pts.end());
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (!(pts[k].first > pts[k - 1].first) || !(pts[k].second > pts[k - 1].second))
      throw std::invalid_argument("grading: sizes and percent passing must both increase");
  if (pts.size() < 2) throw std::invalid_argument("grading: need at least two points");
  // Extend with the end slopes to 0% and 100%.
  auto extend = [&](std::size_t a, std::size_t b, double target) {
    const double la = std::log(pts[a].first), lb = std::log(pts[b].first);
    const double slope = (lb - la) / (pts[b].second - pts[a].second);  // log-size per percent
    return std::exp(lb + slope * (target - pts[b].second));
  };
  if (pts.front().second > 0) pts.insert(pts.begin(), {extend(1, 0, 0), 0.0});
  if (pts.back().second < 100) pts.push_back({extend(pts.size() - 2, pts.size() - 1, 100), 100.0});
  for (const auto& [d, p] : pts) {
    log_d_.push_back(std::log(d));
    percent_.push_back(p);
  }
}

double GradingCurve::size_at(double p) const {
  p = std::clamp(p, 0.0, 100.0);
  std::size_t k = 1;
  while (k + 1 < percent_.size() && percent_[k] < p) ++k;
  const double t = (p - percent_[k - 1]) / (percent_[k] - percent_[k - 1]);
  return scale_ * std::exp(log_d_[k - 1] + t * (log_d_[k] - log_d_[k - 1]));
}

std::vector<double> GradingCurve::sample_radii(std::size_t n, stats::Random& rng) const {
  // Draw by mass (inverse CDF of percent passing), accept with probability (d_min/d)^3: the
  // accepted sizes are distributed by number.
  const double dmin = d_min();
  std::vector<double> r;
  r.reserve(n);
  while (r.size() < n) {
    const double d = size_at(100 * rng.uniform());
    if (rng.uniform() <= std::pow(dmin / d, 3)) r.push_back(0.5 * d);
  }
  return r;
}

double GradingCurve::mean_volume() const {
  // E_number[d^3] = 1 / E_mass[1/d^3] (number density = mass density / d^3).
  double inv = 0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    const double d = size_at(100.0 * (k + 0.5) / steps);
    inv += 1.0 / (d * d * d) / steps;
  }
  return std::numbers::pi / 6.0 / inv;
}

}  // namespace liq::lab
