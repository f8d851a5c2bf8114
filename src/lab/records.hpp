#pragma once
// One row of a replica's records: the macroscopic state and the fabric measures (DESIGN.md
// section 4), taken at every peak and trough of the loading and at a configured interval.
// Field names and units are listed once (state_fields) for the output files.
#include <vector>

#include "lab/triaxial_cell.hpp"
#include "measure/porosity.hpp"

namespace liq::lab {

struct StateRecord {
  double event = 0;        // 0 interval, 1 peak, 2 trough, 3 end of loading
  double time = 0;         // s, physical time of the loading (phase / 2 pi f)
  double sim_time = 0;     // s, simulated time since the start of the stage
  double cycle = 0;        // cycles (fractional)
  double eps_a = 0;        // axial strain since the start of the stage, compression +
  double eps_v = 0;        // volumetric strain since the start of the stage (drift if undrained)
  double q_target = 0, q = 0, p = 0;  // Pa
  double sigma1 = 0, sigma3 = 0;      // Pa, axial and radial effective stress
  double du = 0, ru = 0;              // Pa, -
  double Z = 0, Zm = 0;
  double porosity = 0, porosity_spheres = 0;
  double strong = 0, weak = 0;        // counts
  // Contact-normal fabric phi = (1/C) sum n n: eigenvalues, l1 - l3, and a_c (fabric.hpp).
  double fabric_l1 = 0, fabric_l2 = 0, fabric_l3 = 0, fabric_anisotropy = 0, fabric_ac = 0;
  // Force-weighted fabric sum fn n n / sum fn, the same measures; its "a_c" is about a_c + a_n
  // (contact and force anisotropy together), not the normal-force anisotropy.
  double force_l1 = 0, force_l2 = 0, force_l3 = 0, force_anisotropy = 0, force_ac = 0;
  double force_an = 0;  // normal-force anisotropy a_n (Ouadfel & Rothenburg; force_anisotropy.hpp)
  double e_strain = 0, e_kinetic = 0, e_slip = 0, e_rolling_slip = 0, e_damping_dashpot = 0, e_damping_local = 0,
         e_boundary = 0;  // J, ledger since the end of preparation
  double unbalanced = 0;  // unbalanced-force ratio
  double inertial = 0;    // inertial number
};

struct Field {
  const char* name;
  const char* unit;
  double StateRecord::*member;
};
const std::vector<Field>& state_fields();

// Fills the fabric, porosity, energy and unbalanced-force fields from the system now.
void measure_state(const TriaxialCell& cell, const std::vector<measure::MeasurementSphere>& spheres,
                   StateRecord& r);

}  // namespace liq::lab
