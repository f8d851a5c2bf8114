#pragma once
// Porosity of the whole specimen, inside measurement spheres (paper 4.3, fig. 10) and inside a
// core cylinder (a cylinder specimen's measurement region), from exact intersection volumes:
//   lens(R, r, d) = pi (R + r - d)^2 (d^2 + 2dr - 3r^2 + 2dR + 6rR - 3R^2) / (12 d)
// for |R - r| < d < R + r (the whole smaller sphere when d <= |R - r|). The solid volume counts
// each particle once: the lens of every overlapping pair is taken off (inside a measurement
// sphere: the lenses whose contact point lies inside). Periodic cells use the nearest image.
// A sphere's part inside a finite cylinder has no closed form when the sphere crosses the
// lateral surface: it is the integral over height of the exact circle-circle intersection
// area, split where that area changes form and integrated by GSL's CQUAD.
#include <cmath>
#include <vector>

#include "dem/system.hpp"
#include "measure/contacts.hpp"

namespace liq::measure {

double sphere_volume(double r);
double lens_volume(double R, double r, double d);

// Volume of the particles, m3, overlaps counted once.
double solid_volume(const dem::System& s, const std::vector<Contact>& contacts);

struct MeasurementSphere {
  dem::Vec3 centre = dem::Vec3::Zero();
  double radius = 0;  // m
};

// 1 - (solid volume inside)/(sphere volume).
double sphere_porosity(const dem::System& s, const std::vector<Contact>& contacts,
                       const MeasurementSphere& m);

// A finite cylinder with its axis along z through (x, y) of `axis`, between z_lo and z_hi.
struct MeasurementCylinder {
  dem::Vec3 axis = dem::Vec3::Zero();  // m, only x and y are used
  double radius = 0;                   // m
  double z_lo = 0, z_hi = 0;           // m
  double volume() const;
  bool contains(const dem::Vec3& x) const {
    return x.z() > z_lo && x.z() < z_hi && std::hypot(x.x() - axis.x(), x.y() - axis.y()) < radius;
  }
};

// Volume of the sphere (centre c, radius r) inside the cylinder, m3.
double sphere_cylinder_volume(const dem::Vec3& c, double r, const MeasurementCylinder& m);

// 1 - (solid volume inside)/(cylinder volume); not for periodic cells.
double cylinder_porosity(const dem::System& s, const std::vector<Contact>& contacts,
                         const MeasurementCylinder& m);

inline double void_ratio(double porosity) { return porosity / (1 - porosity); }
inline double porosity_of_void_ratio(double e) { return e / (1 + e); }

}  // namespace liq::measure
