#include <algorithm>
#include <cmath>

#include "lab/specimen.hpp"
#include "lab/stages.hpp"

namespace liq::lab {

std::vector<measure::MeasurementSphere> LabContext::spheres() const {
  return measurement_spheres(cell, spec.specimen.measurement_spheres, d50);
}

double inertial_number(const LabContext& c, double strain_rate, double p) {
  const double rho = c.spec.material.particle_density;
  const double p_ref = std::max(p, 0.05 * c.result.sigma3c);
  return std::abs(strain_rate) * c.d50 * std::sqrt(rho / p_ref);
}

void consolidate(LabContext& c) {
  const double s3 = c.spec.consolidation.sigma3;
  StageCheck check{"consolidation", 0, {}};
  check.steps = hold_until_equilibrium(c.cell, c.servo, AxisControl::stress(s3),
                                       AxisControl::stress(s3), c.spec.consolidation.tolerance,
                                       4000000, &check.equilibrium);
  c.result.stages.push_back(check);
  c.result.sigma3c = s3;
  // The density the test starts from is the consolidated one (the material's friction is back).
  auto& r = c.result;
  r.e_reached = measured_void_ratio(c.cell, c.d50);
  if (r.e_max_dem > r.e_min_dem) r.Dr_reached = (r.e_max_dem - r.e_reached) / (r.e_max_dem - r.e_min_dem);
}

}  // namespace liq::lab
