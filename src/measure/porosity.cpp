#include "measure/porosity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace liq::measure {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

double lens_volume(double R, double r, double d) {
  if (d >= R + r) return 0.0;
  if (d <= std::abs(R - r)) return sphere_volume(std::min(R, r));
  const double s = R + r - d;
  return std::numbers::pi * s * s * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) /
         (12 * d);
}

double solid_volume(const dem::System& s, const std::vector<Contact>& contacts) {
  const auto& p = s.particles();
  double v = 0;
  for (std::size_t i = 0; i < p.size(); ++i) v += sphere_volume(p.radius(i));
  for (const auto& c : contacts)
    if (c.j >= 0) v -= lens_volume(p.radius(c.i), p.radius(std::size_t(c.j)), c.l.norm());
  return v;
}

double sphere_porosity(const dem::System& s, const std::vector<Contact>& contacts,
                       const MeasurementSphere& m) {
  const auto& p = s.particles();
  const dem::PeriodicCell* cell = s.cell();
  auto nearest = [&](dem::Vec3 d) {  // nearest periodic image of a separation
    if (cell)
      for (int a = 0; a < 3; ++a) d[a] -= cell->L[a] * std::round(d[a] / cell->L[a]);
    return d;
  };
  double inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    inside += lens_volume(m.radius, p.radius(i), nearest(p.position(i) - m.centre).norm());
  for (const auto& c : contacts) {
    if (c.j < 0) continue;
    const double ri = p.radius(c.i), d = c.l.norm();
    const double a = (d * d + ri * ri - std::pow(p.radius(std::size_t(c.j)), 2)) / (2 * d);
    const dem::Vec3 point = p.position(c.i) + (a / d) * c.l;  // centre of the contact disc
    if (nearest(point - m.centre).norm() < m.radius)
      inside -= lens_volume(ri, p.radius(std::size_t(c.j)), d);
  }
  return 1.0 - inside / sphere_volume(m.radius);
}

}  // namespace liq::measure
