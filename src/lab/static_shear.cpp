#include <cmath>

#include "lab/specimen.hpp"
#include "lab/stages.hpp"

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
    const double v0 = c.cell.volume();
    long k = 0, good = 0;
    double error = 1;
    for (; k < ramp + 2000000 && good < 500; ++k) {
      sys.compute_forces();
      const Stresses st = c.cell.stresses();
      const double q_target = ss.q * std::min(1.0, double(k + 1) / double(ramp));
      c.servo.apply_undrained(st, AxisControl::stress(st.radial + q_target), v0);
      sys.advance();
      error = std::abs(st.q() - ss.q) / ss.q;
      good = (k >= ramp && error < c.spec.consolidation.tolerance) ? good + 1 : 0;
    }
    check.steps = k;
    check.equilibrium.stress_error = error;
    check.equilibrium.unbalanced_ratio = unbalanced_ratio(sys);
    check.equilibrium.kinetic = sys.ledger().kinetic;
    c.result.du_static = s3 - c.cell.stresses().radial;
    c.result.sigma3c = s3;  // ru counts from the consolidation stress when shear is undrained
  }
  c.result.stages.push_back(check);
}

}  // namespace liq::lab
