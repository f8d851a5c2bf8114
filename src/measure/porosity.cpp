#include "measure/porosity.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace liq::measure {
namespace {
constexpr double kPi = std::numbers::pi;

// Centre of the contact disc of a particle pair: the lens is counted where this point lies.
dem::Vec3 contact_point(const dem::Particles& p, const Contact& c) {
  const double ri = p.radius(c.i), d = c.l.norm();
  const double a = (d * d + ri * ri - std::pow(p.radius(std::size_t(c.j)), 2)) / (2 * d);
  return p.position(c.i) + (a / d) * c.l;
}

// Area common to two discs of radii a and b whose centres are d apart.
double disc_overlap_area(double a, double b, double d) {
  if (d >= a + b) return 0.0;
  if (d <= std::abs(a - b)) return kPi * std::pow(std::min(a, b), 2);
  const double ca = std::clamp((d * d + a * a - b * b) / (2 * d * a), -1.0, 1.0);
  const double cb = std::clamp((d * d + b * b - a * a) / (2 * d * b), -1.0, 1.0);
  const double k = (-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b);
  return a * a * std::acos(ca) + b * b * std::acos(cb) - 0.5 * std::sqrt(std::max(k, 0.0));
}

struct Workspace {
  gsl_integration_cquad_workspace* w;
  Workspace() : w(gsl_integration_cquad_workspace_alloc(100)) {
    if (!w) throw std::bad_alloc();
    gsl_set_error_handler_off();  // a failed integral is reported by its status, not an abort
  }
  ~Workspace() { gsl_integration_cquad_workspace_free(w); }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
};

struct Slices {
  double zc, r, d, R;
};

double slice_area(double z, void* p) {
  const auto& s = *static_cast<const Slices*>(p);
  const double rho2 = s.r * s.r - (z - s.zc) * (z - s.zc);
  return rho2 > 0 ? disc_overlap_area(std::sqrt(rho2), s.R, s.d) : 0.0;
}

double sphere_cylinder_volume(const dem::Vec3& c, double r, const MeasurementCylinder& m,
                              Workspace& ws) {
  const double lo = std::max(m.z_lo, c.z() - r), hi = std::min(m.z_hi, c.z() + r);
  if (hi <= lo) return 0.0;
  const double d = std::hypot(c.x() - m.axis.x(), c.y() - m.axis.y());
  if (d - r >= m.radius) return 0.0;
  if (d + r <= m.radius) {  // whole discs: the slab of the sphere between lo and hi
    const double u = lo - c.z(), v = hi - c.z();
    return kPi * (r * r * (v - u) - (v * v * v - u * u * u) / 3);
  }
  // The slice area changes form where the slice radius equals |R - d| or R + d: integrate
  // each smooth piece on its own.
  std::vector<double> cuts{lo, hi};
  for (double rho : {std::abs(m.radius - d), m.radius + d})
    if (rho < r) {
      const double h = std::sqrt(r * r - rho * rho);
      for (double z : {c.z() - h, c.z() + h})
        if (z > lo && z < hi) cuts.push_back(z);
    }
  std::sort(cuts.begin(), cuts.end());
  Slices slices{c.z(), r, d, m.radius};
  gsl_function f{&slice_area, &slices};
  double v = 0;
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    double piece = 0, err = 0;
    std::size_t evaluations = 0;
    if (cuts[k] <= cuts[k - 1]) continue;
    const int status = gsl_integration_cquad(&f, cuts[k - 1], cuts[k], 0.0, 1e-10, ws.w, &piece,
                                             &err, &evaluations);
    if (status != GSL_SUCCESS)
      throw std::runtime_error(std::string("sphere-cylinder volume: ") + gsl_strerror(status));
    v += piece;
  }
  return v;
}
}  // namespace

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
  for (const auto& c : contacts)
    if (c.j >= 0 && nearest(contact_point(p, c) - m.centre).norm() < m.radius)
      inside -= lens_volume(p.radius(c.i), p.radius(std::size_t(c.j)), c.l.norm());
  return 1.0 - inside / sphere_volume(m.radius);
}

double MeasurementCylinder::volume() const { return kPi * radius * radius * (z_hi - z_lo); }

double sphere_cylinder_volume(const dem::Vec3& c, double r, const MeasurementCylinder& m) {
  Workspace ws;
  return sphere_cylinder_volume(c, r, m, ws);
}

double cylinder_porosity(const dem::System& s, const std::vector<Contact>& contacts,
                         const MeasurementCylinder& m) {
  if (s.cell()) throw std::invalid_argument("cylinder porosity: not for a periodic cell");
  const auto& p = s.particles();
  Workspace ws;
  double inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    inside += sphere_cylinder_volume(p.position(i), p.radius(i), m, ws);
  for (const auto& c : contacts) {
    if (c.j < 0) continue;
    if (m.contains(contact_point(p, c)))
      inside -= lens_volume(p.radius(c.i), p.radius(std::size_t(c.j)), c.l.norm());
  }
  return 1.0 - inside / m.volume();
}

}  // namespace liq::measure
