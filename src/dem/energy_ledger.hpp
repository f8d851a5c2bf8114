#pragma once
// The energy ledger, kept by the engine every step (DESIGN.md section 3, paper section 4.6).
// Stored terms are values now; the others accumulate from the last reset (the lab resets it
// after specimen preparation, whose radius growth and friction changes inject energy that no
// term records). Balance:
//   boundary_work + effect work = d(kinetic + strain) + slip + rolling_slip + damping
// (damping = dashpot + local)
// and its error is judged against boundary_work_abs, the sum of |increments|: the net work of
// a cyclic test is a small difference of large flows. "Damping" is numerical (dashpots and
// Cundall local damping), not the paper's "viscous particle-fluid" energy.
#include <string>
#include <utility>
#include <vector>

namespace liq::dem {

struct EnergyLedger {
  double kinetic = 0;  // J, at the last whole step, translation + rotation
  double strain = 0;   // J, in the contact springs: 0.5 Fn^2/kn + 0.5 |Fs|^2/ks (+ rolling)

  double slip = 0;               // J, friction work of the tangential law
  double rolling_slip = 0;       // J, work dissipated by the rolling law at its moment limit
  double damping_dashpot = 0;    // J, viscous contact dashpots
  double damping_local = 0;      // J, local (Cundall) damping
  double boundary_work = 0;      // J, work of walls and of cell deformation on the particles
  double boundary_work_abs = 0;  // J, sum of |per-step increments| of boundary_work
  std::vector<std::pair<std::string, double>> effect_work;  // J, per body-force effect

  double kinetic0 = 0, strain0 = 0;  // stored terms at the reset

  double effects_total() const {
    double s = 0;
    for (const auto& e : effect_work) s += e.second;
    return s;
  }
  double damping() const { return damping_dashpot + damping_local; }
  double balance_error() const {
    return boundary_work + effects_total() - (kinetic - kinetic0 + strain - strain0) - slip -
           rolling_slip - damping();
  }
  void reset() {
    kinetic0 = kinetic;
    strain0 = strain;
    slip = rolling_slip = damping_dashpot = damping_local = boundary_work = boundary_work_abs = 0;
    for (auto& e : effect_work) e.second = 0;
  }
};

}  // namespace liq::dem
