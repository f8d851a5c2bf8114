// Cyclic undrained loading at constant volume (paper 2.2-2.3, 3.2; DESIGN.md section 4).
// Each step: forces -> the state at t (stresses, strain, ru; criteria; records) -> the axial
// servo aims at sigma_r + q_target(phase) with the lateral boundary holding the volume exactly
// (with integral action, servo_integral.hpp: a specimen straining under a held or slowly moving
// target still gets its q) -> advance -> the waveform clock moves the phase on by
// 2 pi dt/T_sim, slowed when the inertial number (smoothed over ~100 steps) exceeds its bound;
// the walls are never capped, so the target q is always delivered. The engine's physical clock
// (dem/physical_clock.hpp) follows the waveform clock, so rate effects see the lab's frequency.
// The volume held is the drainage law's (drainage.hpp; V0 exactly when undrained).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "lab/checkpoint.hpp"
#include "lab/criteria.hpp"
#include "lab/snapshots.hpp"
#include "lab/stages.hpp"
#include "lab/stop_request.hpp"
#include "lab/waveform.hpp"

namespace liq::lab {

namespace {
// The loop's own variables: with the objects it drives, the state a checkpoint carries.
struct LoopState {
  double phase = 0, sim_time = 0, next_record = 0, i_smooth = 0, clock = 1;
  double q_prev = 0, slope_prev = 0;
  long step = 0;
  double v0 = 0, h0 = 0;        // the specimen's volume and height at the start of cycling
  double seconds_before = 0;    // wall time of the loading up to the checkpoint resumed from
};
}  // namespace

void run_cyclic(LabContext& c, const TimeScale& ts, Checkpoints& checkpoints, dem::StateArchive* resumed) {
  auto& sys = c.cell.system();
  auto& res = c.result;
  const auto& L = c.spec.loading;
  const Waveform wave(L, c.spec.static_shear.q);
  const bool reverses = wave.q_min() < 0;
  LiquefactionCriteria crit(c.spec.criteria, reverses);
  res.primary = crit.primary();
  const double sigma_d = 0.5 * (wave.q_max() - wave.q_min());
  LoopState S;
  S.v0 = c.cell.volume(), S.h0 = c.cell.height();
  S.q_prev = wave.q(0);
  if (resumed) resumed->value("loop", S);  // first: the stage's objects start from its v0
  const double s3c = res.sigma3c;
  const double two_pi = 2 * std::numbers::pi;
  const double bound = c.spec.time_scaling.inertial_bound;
  Snapshots snaps(c.spec.output, sys);
  ServoIntegral integral(ts.modulus, c.servo.settings().alpha, sys.dt(), ts.T1);
  FluidBoundary fluid(c, S.v0, sys.dt() / (L.frequency * ts.T_sim), resumed != nullptr);

  // Everything the loop carries from one step to the next, saved or restored at its top.
  auto checkpoint = [&](dem::StateArchive& a) {
    if (a.saving()) {  // these two are restored before the stage begins (replica.cpp)
      sys.checkpoint(a);
      TimeScale t = ts;
      a.value("time_scale", t);
    }
    c.servo.checkpoint(a);
    integral.checkpoint(a);
    fluid.checkpoint(a);
    crit.checkpoint(a);
    snaps.checkpoint(a);
    a.value("loop", S);
    checkpoint_result(a, res);
  };
  if (resumed) checkpoint(*resumed);
  const double v0 = S.v0, h0 = S.h0;

  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return S.seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  auto record = [&](int event, const Stresses& st, double q_target, double eps_a, double ru,
                    double i_now) {
    StateRecord r;
    r.event = event;
    r.cycle = S.phase / two_pi;
    r.time = r.cycle / L.frequency;
    r.sim_time = S.sim_time;
    r.eps_a = eps_a;
    r.eps_v = c.cell.volumetric_strain(v0);
    r.q_target = q_target;
    r.q = st.q();
    r.p = st.p();
    r.sigma1 = st.axial;
    r.sigma3 = st.radial;
    r.du = s3c - st.radial;
    r.ru = ru;
    r.inertial = i_now;
    measure_state(c.cell, c.spheres(), r);
    (event == 1 || event == 2 ? res.extrema : res.series).push_back(r);
    if (event == 1 || event == 2) res.q_error_max = std::max(res.q_error_max, std::abs(r.q - q_target) / sigma_d);
  };

  for (;; ++S.step) {
    const double cycle = S.phase / two_pi;
    const bool stopping = stop_requested();
    if (checkpoints.due(cycle, stopping)) {
      const double before = S.seconds_before;
      S.seconds_before = elapsed();  // where a resumed loop's clock starts
      dem::StateArchive saved(dem::StateArchive::Mode::save);
      checkpoint(saved);
      S.seconds_before = before;
      const bool written = checkpoints.write(saved, cycle);
      if (stopping)
        throw Interrupted("stopped by " + stop_cause() + " in cyclic loading at cycle " + std::to_string(cycle) +
                          (written ? ", checkpoint written to " + checkpoints.path()
                                   : ", its checkpoint could not be written"));
    } else if (stopping) {
      throw Interrupted("stopped by " + stop_cause() + " in cyclic loading (no checkpoints: nothing kept)");
    }
    // The physical clock follows the waveform's: phase / (2 pi f) physical seconds, and
    // clock / (f T_sim) of them per simulated second (slowed with the waveform clock).
    sys.set_physical_clock({S.phase / (two_pi * L.frequency), S.clock / (L.frequency * ts.T_sim)});
    sys.compute_forces();
    const Stresses st = c.cell.stresses();
    const double q_target = wave.q(S.phase);
    const double eps_a = 1.0 - c.cell.height() / h0;
    const double ru = (s3c - st.radial) / s3c;
    const double i_now = inertial_number(c, c.servo.axial_rate(), st.p());
    const double slope = q_target - S.q_prev;
    const bool reversal = S.step > 1 && slope * S.slope_prev < 0;
    crit.update(cycle, ru, eps_a, reversal);
    res.eps_v_max = std::max(res.eps_v_max, std::abs(c.cell.volumetric_strain(v0)));

    if (reversal) record(S.slope_prev > 0 ? 1 : 2, st, q_target, eps_a, ru, i_now);
    if (cycle >= S.next_record) {
      record(0, st, q_target, eps_a, ru, i_now);
      S.next_record += c.spec.output.interval;
    }
    snaps.maybe_write(cycle, sys);
    if (slope != 0) S.slope_prev = slope;
    S.q_prev = q_target;
    if (crit.primary_met() || cycle >= double(L.cycles)) {
      record(3, st, q_target, eps_a, ru, i_now);  // the state the outcome was decided on
      break;
    }

    const double v_hold = fluid.volume_for(s3c - st.radial);
    c.servo.apply_undrained(st, AxisControl::stress(st.radial + q_target), v_hold, &integral);
    const double dt = sys.dt();
    sys.advance();
    S.sim_time += dt;
    S.i_smooth += 0.01 * (i_now - S.i_smooth);
    S.clock = S.i_smooth > bound ? bound / S.i_smooth : 1.0;
    res.clock_min = std::min(res.clock_min, S.clock);
    res.inertial_max = std::max(res.inertial_max, S.i_smooth);
    S.phase += two_pi * dt / ts.T_sim * S.clock;
    if (S.step % 2000 == 0) {
      const double remaining = cycle > 0.05 ? elapsed() / cycle * (double(L.cycles) - cycle) : -1.0;
      c.progress.tick("cyclic", cycle, ru, eps_a, elapsed(), remaining);
    }
  }
  fluid.finish();
  res.cycles_run = S.phase / two_pi;
  res.liquefied = crit.primary_met();
  res.censored = !res.liquefied;
  res.flow_first_load = crit.flow_first_load();
  res.N_L = res.liquefied ? crit.primary_cycle() : double(L.cycles);
  res.N_ru = crit.ru.cycle;
  res.N_double_amplitude = crit.double_amplitude.cycle;
  res.N_single_amplitude = crit.single_amplitude.cycle;
  res.N_peak_strain = crit.peak_strain.cycle;
  res.ru_peak = crit.ru_peak;
  res.eps_peak = crit.eps_peak;
  res.seconds_per_cycle = elapsed() / std::max(res.cycles_run, 1e-9);
}

}  // namespace liq::lab
