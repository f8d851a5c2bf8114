#pragma once
// Specimens (paper 3.4; DESIGN.md section 4): particle sizes from the material's grading curve
// times the size scale, placed by random sequential addition in the periodic cell or in an
// enlarged cylinder, then compressed isotropically by the servo to sigma'_3c with a friction
// coefficient mu_prep ("friction during preparation"): mu_prep = 0 gives the densest packing
// the DEM material reaches, a high mu_prep the loosest. Relative density is defined against
// those DEM limits (density_limits.hpp), not the lab's e_min/e_max. The alternative
// preparation, radius expansion, grows the radii at fixed boundary to the target void ratio
// with the material's friction, then consolidates.
#include <cstdint>
#include <memory>
#include <vector>

#include "io/replica_spec.hpp"
#include "lab/servo.hpp"
#include "lab/triaxial_cell.hpp"
#include "measure/porosity.hpp"

namespace liq::lab {

struct Specimen {
  std::unique_ptr<TriaxialCell> cell;
  std::vector<measure::MeasurementSphere> spheres;  // for porosity (and Dr in a cylinder)
  double d50 = 0;          // m, scaled
  double void_ratio = 0;   // at the end of preparation
  double mu_prep = 0;
  long steps = 0;
  int attempts = 1;  // preparations made to reach the target Dr (the closest is kept)
  int descent_steps = 0;  // friction steps of a friction descent (friction_descent.hpp)
  Equilibrium equilibrium;
};

// The most steps a preparation's servo may take to reach equilibrium at one friction.
inline constexpr long kMaxPrepSteps = 4000000;

// The contact model of the material with another friction coefficient.
dem::ContactModel with_friction(const dem::ContactModelSpec& spec, double mu);

// A cell of the specimen's geometry holding the material's system (its friction and effects)
// and no particles: the frame a checkpoint's state is restored into (checkpoint.hpp).
std::unique_ptr<TriaxialCell> empty_cell(const io::MaterialSpec& m, const io::SpecimenSpec& s);
// The same with sliding friction mu (a preparation's state is restored into it).
std::unique_ptr<TriaxialCell> empty_cell(const io::MaterialSpec& m, const io::SpecimenSpec& s, double mu);

// Number of particles for the spec (periodic: given; cylinder: from the target void ratio).
long particle_count(const io::MaterialSpec& m, const io::SpecimenSpec& s, double e_target);

// Generates and compresses a specimen to sigma3 with friction mu_prep (the material's friction
// is restored at the end, contacts as they are). Throws std::runtime_error if the servo does
// not converge.
Specimen prepare_by_friction(const io::MaterialSpec& m, const io::SpecimenSpec& s, long particles,
                             double sigma3, double mu_prep, std::uint64_t seed,
                             const ServoSettings& servo);

// As prepare_by_friction, but the friction stays mu_prep (a later stage of the preparation
// goes on from there); restore_material_friction ends it.
Specimen compact_by_friction(const io::MaterialSpec& m, const io::SpecimenSpec& s, long particles,
                             double sigma3, double mu_prep, std::uint64_t seed,
                             const ServoSettings& servo);
void restore_material_friction(const io::MaterialSpec& m, TriaxialCell& cell);

// Radius expansion to the target void ratio inside a fixed boundary, then consolidation.
Specimen prepare_by_radius_expansion(const io::MaterialSpec& m, const io::SpecimenSpec& s,
                                     long particles, double sigma3, double e_target,
                                     std::uint64_t seed, const ServoSettings& servo);

// Measurement spheres for the specimen as it is now (paper fig. 10): periodic, n spheres of a
// quarter of the smallest side; cylinder, n spheres on the axis at least 3 d50 from all walls.
std::vector<measure::MeasurementSphere> measurement_spheres(const TriaxialCell& cell, long n,
                                                            double d50);

// A cylinder specimen's measurement region: the core at least 3 d50 from the plates and the
// lateral wall (DESIGN.md section 4), the largest region the wall-free porosity can come from.
measure::MeasurementCylinder core_cylinder(const TriaxialCell& cell, double d50);

// Particles whose centre lies in the core cylinder: the sample its void ratio (and Dr) comes from.
long core_particles(const TriaxialCell& cell, double d50);

// Void ratio now: periodic, the whole cell; cylinder, the core cylinder.
double measured_void_ratio(const TriaxialCell& cell, double d50);

// Holds the given stresses (servo) until the stress error is below `tolerance` and the
// unbalanced-force ratio below 1e-3 for 500 steps; returns the steps taken.
long hold_until_equilibrium(TriaxialCell& cell, Servo& servo, AxisControl axial,
                            AxisControl lateral, double tolerance, long max_steps,
                            Equilibrium* out);

}  // namespace liq::lab
