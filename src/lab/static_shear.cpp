#include <cmath>

#include "lab/specimen.hpp"
#include "lab/stages.hpp"
#include "lab/stop_request.hpp"

namespace liq::lab {

// Drained: the axial stress ramps from sigma'_3c to sigma'_3c + q_s with the lateral stress
// held, then the specimen settles (anisotropic consolidation); the valves close afterwards.
// Undrained (the paper's PFC samples, `paper_pfc`): at constant volume the axial servo ramps
// the deviator to q_s; the lateral stress drops by du, the instantaneous pore pressure (the
// paper's 9.25-9.30 kPa for 30 kPa).
void apply_static_shear(LabContext& c) {
  const auto& ss = c.spec.static_shear;
  const double s3 = c.spec.consolidation.sigma3;
  auto& sys = c.cell.system();
  if (ss.q <= 0) {
    c.result.sigma3c = c.cell.stresses().radial > 0 ? c.cell.stresses().radial : s3;
    return;
  }
  const long ramp = 20000;  // steps; the stress changes by q/ramp per step
  StageCheck check{ss.drainage == "drained" ? "static shear (drained)" : "static shear (undrained)",
                   0, {}};
  if (ss.drainage == "drained") {
    for (long k = 0; k < ramp; ++k) {
      if (k % 1000 == 0) stop_if_requested("static shear");
      sys.compute_forces();
      const double target = s3 + ss.q * double(k + 1) / double(ramp);
      c.servo.apply(c.cell.stresses(), AxisControl::stress(target), AxisControl::stress(s3));
      sys.advance();
    }
    check.steps = ramp + hold_until_equilibrium(c.cell, c.servo, AxisControl::stress(s3 + ss.q),
                                                AxisControl::stress(s3),
                                                c.spec.consolidation.tolerance, 4000000,
                                                &check.equilibrium);
    c.result.sigma3c = c.cell.stresses().radial;
  } else {
    // du is the drop of the lateral stress from its mean over a window before the ramp to its
    // mean over the accepted window after it (the consolidation stage holds the stress to its
    // tolerance only, which is not fine enough for a 1 kPa step).
    const double v0 = c.cell.volume();
    const long window = 500;
    double before = 0, after = 0;
    for (long k = 0; k < window; ++k) {
      sys.compute_forces();
      const Stresses st = c.cell.stresses();
      before += st.radial / double(window);
      c.servo.apply_undrained(st, AxisControl::stress(st.radial), v0);
      sys.advance();
    }
    long k = 0, good = 0;
    double error = 1;
    for (; k < ramp + 2000000 && good < window; ++k) {
      if (k % 1000 == 0) stop_if_requested("static shear");
      sys.compute_forces();
      const Stresses st = c.cell.stresses();
      const double q_target = ss.q * std::min(1.0, double(k + 1) / double(ramp));
      c.servo.apply_undrained(st, AxisControl::stress(st.radial + q_target), v0);
      sys.advance();
      error = std::abs(st.q() - ss.q) / ss.q;
      const bool ok = k >= ramp && error < c.spec.consolidation.tolerance;
      after = ok ? after + st.radial : 0;
      good = ok ? good + 1 : 0;
    }
    after /= double(std::max(good, 1L));
    check.steps = window + k;
    check.equilibrium.stress_error = error;
    check.equilibrium.unbalanced_ratio = unbalanced_ratio(sys);
    check.equilibrium.kinetic = sys.ledger().kinetic;
    c.result.du_static = before - after;
    c.result.sigma3c = before;  // ru counts from the consolidated lateral stress
  }
  c.result.stages.push_back(check);
}

}  // namespace liq::lab
