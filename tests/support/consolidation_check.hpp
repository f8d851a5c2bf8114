#pragma once
// Isotropic consolidation over 5 packing seeds (issue 3, acceptance 2; issue 11, item 6).
//
// The stage stops when every boundary stress is within its tolerance (1%) of sigma'_3c and the
// unbalanced-force ratio is below 1e-3 for 500 steps; checking the same 1% afterwards would only
// repeat that stop criterion. Instead the test asks whether the specimen it hands over is in a
// true equilibrium, not a momentary pass of a servo still moving its boundary: when the stage
// ends the boundary is frozen (every wall and cell rate zero, no servo) and the specimen is left
// alone for 10 axial periods T_1. A specimen in equilibrium keeps its stresses; one that the
// servo was still pushing through the target, or that creeps, relaxes or rings by more than the
// tolerance within that time. Checked after the stage:
//  - every boundary stress stays within 1% of sigma'_3c at every step of the hold (the hold is
//    10 T_1, T_1 = 4 H sqrt(rho_bulk/M) estimated with the affine (upper-bound) modulus of the
//    contacts, so it is at least as short as the T_1 the loading stage measures: the check is
//    then at worst shorter than stated, never longer);
//  - at the end of the hold the kinetic energy left in the particles is too small to move the
//    stress by the tolerance: the contacts are linear springs, so their stored energy is
//    quadratic in the forces (E_strain ~ sigma^2), and E_kin stored in them would move the
//    stress by sigma E_kin / (2 E_strain), which must be below 1% of sigma'_3c; and the
//    unbalanced-force ratio stays below 1e-3 (the stage's own equilibrium level) without a servo;
//  - cylinder only: the Love-Weber stress of the particles (contact forces and branch vectors of
//    every particle-particle and particle-wall contact over the specimen volume) equals the wall
//    stresses (plate forces over the plate area, lateral force over the lateral area) within 1%.
//    The two are different measures - one from each particle's contacts, one from the wall
//    force sums - equal only when every particle is in force balance (the average-stress
//    theorem: sum_p sum_c (x_c - x_p) f_c = sum_walls x_c f_c when sum_c f_c = 0); the walls are
//    frictionless, so no wall shear enters. The periodic cell has only the Love-Weber measure.
// And the reached Dr (after consolidation, with the material's friction back) is within 0.03 of
// the target on average and within 0.06 for each seed. Dr is measured against the DEM's own
// limits of the same specimen type; in a cylinder the void ratio is that of the measurement
// spheres, at least 3 d50 from every wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dem/stress.hpp"
#include "lab/specimen.hpp"
#include "lab/stages.hpp"
#include "measure/contacts.hpp"
#include "measure/porosity.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {

struct Consolidated {
  lab::Stresses stress;     // at the end of the hold
  double max_deviation = 0;  // max |sigma - sigma3| / sigma3 over the boundaries and the hold
  double unbalanced = 0, kinetic = 0, strain = 0;  // -, J, J
  long hold_steps = 0;
  double T1_steps = 0;
  bool has_love_weber = false;
  double lw_axial = 0, lw_radial = 0;  // Pa, compression positive
  double Dr = 0;
  long particles = 0;
};

inline Consolidated consolidate(const io::ReplicaSpec& spec) {
  Silent silent;
  lab::ReplicaResult res;
  lab::Specimen sp = lab::prepare_specimen(spec, silent, res);
  auto& cell = *sp.cell;
  auto& sys = cell.system();
  sys.set_local_damping(spec.material.local_damping);
  lab::Servo servo(cell, lab::ServoSettings{});
  lab::LabContext ctx{spec, cell, servo, sp.d50, silent, res};
  lab::consolidate(ctx);

  Consolidated out;
  out.Dr = res.Dr_reached;
  out.particles = res.particles;
  const double s3 = spec.consolidation.sigma3;
  const bool cylinder = cell.geometry() == "cylinder";
  if (cylinder) sys.track_virial(true);  // the Love-Weber stress beside the wall stresses
  // T_1 from the affine modulus of the contacts (an upper bound of the specimen's modulus).
  const double solid = measure::solid_volume(sys, measure::current_contacts(sys)) / cell.volume();
  const double rho_bulk = spec.material.particle_density * solid;
  const double T1 = 4 * cell.height() * std::sqrt(rho_bulk / cell.axial_stiffness());
  out.T1_steps = T1 / sys.dt();
  out.hold_steps = long(std::ceil(10 * out.T1_steps));
  for (long k = 0; k < out.hold_steps; ++k) {
    sys.compute_forces();
    const lab::Stresses st = cell.stresses();
    for (double s : {st.top, st.bottom, st.lateral_x, st.lateral_y})
      out.max_deviation = std::max(out.max_deviation, std::abs(s - s3) / s3);
    cell.set_rates(0, 0, 0);  // frozen boundary, no servo
    sys.advance();
  }
  out.unbalanced = lab::unbalanced_ratio(sys);
  out.kinetic = sys.ledger().kinetic;
  out.strain = sys.strain_energy();
  sys.compute_forces();
  out.stress = cell.stresses();
  if (cylinder) {
    const dem::Mat3 lw = dem::love_weber_stress(sys.force_sums(), cell.volume());
    out.has_love_weber = true;
    out.lw_axial = lw(2, 2);
    out.lw_radial = 0.5 * (lw(0, 0) + lw(1, 1));
  }
  return out;
}

inline void check_seeds(const std::string& config, std::vector<std::string> overrides) {
  const double target = 0.4;
  overrides.push_back("specimen.relative_density=0.4");
  overrides.push_back("consolidation.sigma3=100.0e3");
  double sum = 0;
  const int seeds = 5;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto o = overrides;
    o.push_back("specimen.seed=" + std::to_string(seed));
    const auto c = consolidate(lab_spec(config, o));
    const auto& st = c.stress;
    const double d_sigma = c.kinetic / (2 * c.strain);  // relative to sigma3c
    std::printf("%s seed %d (%ld particles): held %ld steps (10 T_1, T_1 >= %.0f steps): max |sigma - "
                "sigma3c| %.3f%%, at the end top %.2f bottom %.2f lateral %.2f/%.2f kPa, E_kin/(2 E_strain) "
                "%.1e, unbalanced %.1e, Dr %.3f\n",
                config.c_str(), seed, c.particles, c.hold_steps, c.T1_steps, 100 * c.max_deviation,
                st.top / 1e3, st.bottom / 1e3, st.lateral_x / 1e3, st.lateral_y / 1e3, d_sigma, c.unbalanced, c.Dr);
    EXPECT_LT(c.max_deviation, 0.01) << "seed " << seed << ": the stresses moved off sigma'_3c in the hold";
    EXPECT_LT(d_sigma, 0.01) << "seed " << seed;
    EXPECT_LT(c.unbalanced, 1e-3) << "seed " << seed;
    if (c.has_love_weber) {
      std::printf("  Love-Weber axial %.3f kPa (plates %.3f), radial %.3f kPa (lateral wall %.3f)\n",
                  c.lw_axial / 1e3, st.axial / 1e3, c.lw_radial / 1e3, st.radial / 1e3);
      EXPECT_NEAR(c.lw_axial, st.axial, 0.01 * st.axial) << "seed " << seed;
      EXPECT_NEAR(c.lw_radial, st.radial, 0.01 * st.radial) << "seed " << seed;
    }
    EXPECT_NEAR(c.Dr, target, 0.06) << "seed " << seed;
    sum += c.Dr;
    std::fflush(stdout);
  }
  std::printf("%s: mean Dr %.3f (target %.2f)\n", config.c_str(), sum / seeds, target);
  EXPECT_NEAR(sum / seeds, target, 0.03);
}

}  // namespace liq::test
