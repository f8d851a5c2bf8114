#include "lab/replica.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "dem/contact_forces.hpp"
#include "dem/error.hpp"
#include "io/config_reader.hpp"
#include "lab/checkpoint.hpp"
#include "lab/specimen.hpp"
#include "lab/stage_cost.hpp"
#include "lab/stages.hpp"
#include "lab/stop_request.hpp"
#include "measure/packing_digest.hpp"

namespace liq::lab {
namespace {

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// The stages between the prepared specimen and its loading: consolidation, static shear, the
// time scale.
TimeScale stages_before_loading(const io::ReplicaSpec& spec, LabContext& ctx, TriaxialCell& cell) {
  auto& res = ctx.result;
  auto& sys = cell.system();
  res.stage = "consolidation";
  timed_stage(res, "consolidation", sys, [&] { consolidate(ctx); });
  sys.reset_ledger();  // preparation (friction change) injects energy no term records
  res.stage = "static shear";
  timed_stage(res, "static shear", sys, [&] { apply_static_shear(ctx); });

  const auto& L = spec.loading;
  const double s3 = spec.consolidation.sigma3;
  const double amplitude = L.test == "cyclic" ? std::max(L.amplitude, 0.01 * s3) : 0.01 * s3;
  res.stage = "time scaling";
  TimeScale ts;
  timed_stage(res, "time scaling", sys, [&] { ts = measure_time_scale(ctx, amplitude); });
  res.modulus = ts.modulus;
  res.T1 = ts.T1;
  res.T_sim = ts.T_sim;
  res.dt = sys.dt();
  res.dt_crit = sys.critical_timestep();
  res.steps_per_cycle = ts.T_sim / sys.dt();
  res.inertial_bound = spec.time_scaling.inertial_bound;

  ctx.progress.info("specimen: " + std::to_string(res.particles) + " particles, d50 " +
                    fmt("%.3g mm", 1e3 * res.d50) + ", e " + fmt("%.4f", res.e_reached) + ", Dr " +
                    fmt("%.3f", res.Dr_reached) + " (target " + fmt("%.2f", res.Dr_target) +
                    (spec.specimen.preparation == "fixed_friction" ? ", which set the friction only: mu_prep " +
                     fmt("%.4f", res.mu_prep) : "") +
                    "; DEM e_min " + fmt("%.4f", res.e_min_dem) + ", e_max " +
                    fmt("%.4f", res.e_max_dem) + "; lab e_min " + fmt("%.3g", res.e_min_lab) +
                    ", e_max " + fmt("%.3g", res.e_max_lab) + ")");
  ctx.progress.info("dt/dt_crit " + fmt("%.3f", res.dt / res.dt_crit) + " (dt " +
                    fmt("%.3g s", res.dt) + "), inertial-number bound " +
                    fmt("%.1e", res.inertial_bound) + ", T_1 " + fmt("%.3g s", res.T1) + ", T_sim " +
                    fmt("%.3g s", res.T_sim) + " (T_I " + fmt("%.3g s", ts.T_I) + "), steps/cycle " +
                    fmt("%.0f", res.steps_per_cycle) + ", est. wall time/cycle " +
                    fmt("%.3g s", res.steps_per_cycle * ts.seconds_per_step));
  return ts;
}

void run(const io::ReplicaSpec& spec, Progress& progress, Checkpoints& checkpoints, ReplicaResult& res) {
  const auto& m = spec.material;
  std::optional<dem::StateArchive> resumed =
      spec.loading.test == "cyclic" ? checkpoints.resume_from() : std::nullopt;

  // Resumed: the specimen's cell of the right shape, filled with the saved state.
  std::unique_ptr<TriaxialCell> cell_owner;
  double d50 = 0;
  if (resumed) {
    res.stage = "resume from " + checkpoints.path();  // a state that does not fit names the file
    cell_owner = empty_cell(spec.material, spec.specimen);
    cell_owner->system().checkpoint(*resumed);
    checkpoint_result(*resumed, res);
    d50 = res.d50;
  } else {
    Specimen specimen = prepare_specimen(spec, progress, res);
    cell_owner = std::move(specimen.cell);
    d50 = specimen.d50;
  }
  TriaxialCell& cell = *cell_owner;
  auto& sys = cell.system();
  if (!resumed) {
    res.packing_digest = measure::packing_digest(sys.particles());
    sys.set_local_damping(m.local_damping);
    sys.set_timestep({0.0, spec.timestep.safety});
    if (spec.timestep.dt > 0) {
      // A given step must be stable for this specimen's contacts (known only now).
      const double crit = sys.critical_timestep();
      if (spec.timestep.dt > crit)
        throw io::ConfigError(spec.timestep.dt_where + " = " + fmt("%.4g s", spec.timestep.dt) +
                              " is above the stable step of this specimen; valid range (0, " +
                              fmt("%.4g", crit) + "] s (or 0: automatic)");
      sys.set_timestep({spec.timestep.dt, spec.timestep.safety});
    }
  }
  ServoSettings servo_settings;
  servo_settings.alpha = spec.consolidation.servo_alpha;
  Servo servo(cell, servo_settings);
  LabContext ctx{spec, cell, servo, d50, progress, res};

  TimeScale ts;
  if (resumed) {
    resumed->value("time_scale", ts);  // the servo's state comes with the stage's (cyclic_loading.cpp)
  } else {
    ts = stages_before_loading(spec, ctx, cell);
  }

  if (!dem::lane_path_covers(sys.particle_model()))
    progress.info("notice: the contact model " + sys.particle_model().description +
                  " has a law outside the lane lists (src/dem/models/lane_laws.hpp): its pairs run "
                  "one contact at a time, a few times slower");
  res.stage = spec.loading.test == "cyclic" ? "cyclic loading" : "monotonic loading";
  if (!resumed) open_loading_cost(res, res.stage, sys.steps());  // else it came with the checkpoint
  if (spec.loading.test == "cyclic")
    run_cyclic(ctx, ts, checkpoints, resumed ? &*resumed : nullptr);
  else
    run_monotonic(ctx, ts);
  close_loading_cost(res, sys.steps());

  const auto l = sys.ledger();
  res.ledger_error = l.boundary_work_abs > 0 ? std::abs(l.balance_error()) / l.boundary_work_abs : 0;
}

}  // namespace

ReplicaResult run_replica(const io::ReplicaSpec& spec, Progress& progress,
                          const CheckpointSettings& settings) {
  ReplicaResult res;
  const auto t0 = std::chrono::steady_clock::now();
  Checkpoints checkpoints(settings, spec, progress);
  try {
    run(spec, progress, checkpoints, res);
  } catch (const Interrupted& e) {
    res.status = "interrupted";
    res.reason = e.what();
  } catch (const std::exception& e) {
    // Instability, non-finite numbers, a servo that does not converge: a failed replica with
    // its reason, never a crash and never a result that looks like an outcome.
    res.status = "failed";
    res.reason = "in " + res.stage + ": " + e.what();
    res.liquefied = res.censored = false;  // the outcome fields mean nothing now
    res.N_L = 0;
  }
  res.wall_seconds = checkpoints.seconds_before() +
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  settle_loading_wall(res);
  return res;
}

}  // namespace liq::lab
