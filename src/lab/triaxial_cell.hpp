#pragma once
// The boundary of a virtual triaxial specimen: a periodic cuboid cell, or a cylinder between two
// plates (the paper's 70 x 140 mm). Both expose the same controls and read-outs, axis z axial:
//  - stresses, compression positive: axial sigma_a and radial sigma_r (periodic: Love-Weber,
//    the lateral mean; cylinder: plate forces / area and lateral force / lateral area);
//  - strain rates, compression (shortening) positive, applied over the next step;
//  - constant volume (undrained, paper 3.2): the lateral rate follows the axial one so that the
//    volume stays exactly V0 (cylinder R = R0 sqrt(H0/H); cell L_x = L_y = sqrt(V0/L_z));
//  - the boundary stiffness dsigma/deps for the servo gain.
#include <memory>
#include <string>

#include "dem/system.hpp"

namespace liq::lab {

struct Stresses {
  double axial = 0, radial = 0;   // Pa, compression positive
  double top = 0, bottom = 0;     // cylinder: each plate; periodic: both = axial
  double lateral_x = 0, lateral_y = 0;  // periodic: each lateral axis; cylinder: both = radial
  double q() const { return axial - radial; }
  double p() const { return (axial + 2 * radial) / 3; }
};

class TriaxialCell {
 public:
  virtual ~TriaxialCell() = default;
  dem::System& system() { return *system_; }
  const dem::System& system() const { return *system_; }

  virtual std::string geometry() const = 0;
  virtual Stresses stresses() const = 0;  // from the last force evaluation
  virtual double height() const = 0;      // m
  virtual double volume() const = 0;      // m3
  virtual double lateral_area() const = 0;  // cross-section, m2
  // Strain rates for the next step (1/s), compression positive; a periodic cell takes its two
  // lateral axes apart (a cylinder has one radial rate: lateral_y is ignored).
  virtual void set_rates(double axial, double lateral_x, double lateral_y) = 0;
  void set_rates(double axial, double lateral) { set_rates(axial, lateral, lateral); }
  // Boundary stiffness estimates, Pa per unit strain, from the current contacts; axis 0, 1
  // lateral (equal for a cylinder), 2 axial.
  virtual double stiffness(int axis) const = 0;
  double axial_stiffness() const { return stiffness(2); }
  // Whether the lateral axes are controlled apart (periodic) or as one (cylinder).
  virtual bool independent_lateral_axes() const = 0;

  // Axial rate given; lateral rate chosen to keep the volume exactly at `volume0`.
  void set_constant_volume_rates(double axial, double volume0);
  // Volumetric strain from a reference volume (positive = compaction).
  double volumetric_strain(double volume0) const { return 1.0 - volume() / volume0; }

 protected:
  explicit TriaxialCell(std::unique_ptr<dem::System> s) : system_(std::move(s)) {}
  // Lateral size factor for the next step that makes the volume V0 after the axial change.
  virtual double lateral_rate_for_volume(double axial_rate, double volume0) const = 0;

  std::unique_ptr<dem::System> system_;
};

// A periodic cell; the system must have its periodic cell set.
std::unique_ptr<TriaxialCell> make_periodic_cell(std::unique_ptr<dem::System> s);
// Cylinder of radius R centred on the z axis at (cx, cy) between plates at z = 0 and z = H; the
// system gets the three walls (bottom plate, top plate, lateral cylinder).
std::unique_ptr<TriaxialCell> make_cylinder_cell(std::unique_ptr<dem::System> s, double cx,
                                                 double cy, double radius, double height);

}  // namespace liq::lab
