// Monotonic undrained (CU) compression at constant volume to the target axial strain (paper
// 3.5: strain-controlled, quasi-static, stopped at 5%). The strain rate keeps the inertial
// number at half its bound for the current p' (so it slows as p' drops) and below 1e-3 strain
// per periods_T1 * T_1. Records every output.interval of axial strain (1e-4): q, du,
// p' against eps_a; the result gives the peak q and the initial modulus, the slope of q
// against eps_a over the first 0.05% (least squares through the origin). The engine's physical
// clock runs at the lab's strain rate (loading.strain_rate), so rate effects see the lab's.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "lab/snapshots.hpp"
#include "lab/stages.hpp"
#include "lab/stop_request.hpp"

namespace liq::lab {

void run_monotonic(LabContext& c, const TimeScale& ts) {
  auto& sys = c.cell.system();
  auto& res = c.result;
  const double v0 = c.cell.volume(), h0 = c.cell.height();
  const double s3c = res.sigma3c, q0 = c.cell.stresses().q();
  const double bound = c.spec.time_scaling.inertial_bound;
  const double rho = c.spec.material.particle_density;
  const double target = c.spec.loading.axial_strain;
  const double every = c.spec.output.interval;
  const double rate_t1 = 1e-3 / (c.spec.time_scaling.periods_T1 * ts.T1);
  const double phys_rate = c.spec.loading.strain_rate;
  Snapshots snaps(c.spec.output, sys);
  FluidBoundary fluid(c, v0, sys.dt() * rate_t1 / phys_rate);
  double sim_time = 0, next_record = 0, sxy = 0, sxx = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long step = 0;; ++step) {
    if (step % 1000 == 0) stop_if_requested("monotonic loading");
    sys.compute_forces();
    const Stresses st = c.cell.stresses();
    const double eps_a = 1.0 - c.cell.height() / h0;
    const double p_ref = std::max(st.p(), 0.05 * s3c);
    const double rate = std::min(rate_t1, 0.5 * bound / (c.d50 * std::sqrt(rho / p_ref)));
    // The lab's test ran at loading.strain_rate: that many physical seconds per unit strain.
    sys.set_physical_clock({eps_a / phys_rate, rate / phys_rate});
    res.peak_q = std::max(res.peak_q, st.q());
    res.eps_v_max = std::max(res.eps_v_max, std::abs(c.cell.volumetric_strain(v0)));
    if (eps_a <= 5e-4 && eps_a > 0) {
      sxy += eps_a * (st.q() - q0);
      sxx += eps_a * eps_a;
    }
    if (eps_a >= next_record) {
      StateRecord r;
      r.cycle = 0;
      r.sim_time = sim_time;
      r.eps_a = eps_a;
      r.eps_v = c.cell.volumetric_strain(v0);
      r.q = st.q();
      r.p = st.p();
      r.sigma1 = st.axial;
      r.sigma3 = st.radial;
      r.du = s3c - st.radial;
      r.ru = r.du / s3c;
      r.inertial = inertial_number(c, rate, st.p());
      measure_state(c.cell, c.spheres(), r);
      res.series.push_back(r);
      next_record += every;
    }
    snaps.maybe_write(eps_a / target, sys);
    if (eps_a >= target) break;
    c.cell.set_constant_volume_rates(rate, fluid.volume_for(s3c - st.radial));
    const double dt = sys.dt();
    sys.advance();
    sim_time += dt;
    if (step % 2000 == 0) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      c.progress.tick("monotonic", 0, (s3c - st.radial) / s3c, eps_a, el,
                      eps_a > 0.01 * target ? el / eps_a * (target - eps_a) : -1.0);
    }
  }
  fluid.finish();
  res.initial_modulus = sxx > 0 ? sxy / sxx : 0;
}

}  // namespace liq::lab
