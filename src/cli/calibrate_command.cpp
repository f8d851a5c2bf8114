// `mpirun -np K liq calibrate --measured M.yaml --study S.yaml [--free KEY=LO:HI[:START]]...
// [--set KEY=VALUE]... -o cal.h5` (issue 14, item 4): micro-parameters fitted to a measured
// monotonic CU test by ensembles on common random numbers (loop/cu_calibration). Prints every
// trial, then the fitted values with 95% intervals and the targets before and after; writes the
// HDF5 record and, beside it, the calibrated material (cal.material.yaml).
// Exit codes: 0 fitted, 2 bad input or refused (ill-posed: the parameter is named), 3 the fit
// failed (no convergence, too few replicas) or the material as shipped disagrees with it after
// --max-rounds fits (the material is written, flagged), 6 stopped (resume with --resume).
#include <mpi.h>

#include <cstdio>
#include <map>

#include "cli/commands.hpp"
#include "ensemble/scheduler.hpp"
#include "io/config_reader.hpp"
#include "lab/stop_request.hpp"
#include "loop/cu_calibration.hpp"

namespace liq::cli {
namespace {

struct CalibrateOptions {
  loop::CuCalibrationRequest request;
  std::vector<std::string> free;
  double step_fraction = 0.05;
  long max_iterations = 30;
  double dem_relative_density = 0;  // the request's, when given
};

std::string show(const std::string& name, double x) {
  char b[40];
  if (name == "peak_q") std::snprintf(b, sizeof b, "%.4g kPa", x / 1e3);
  else if (name == "initial_modulus") std::snprintf(b, sizeof b, "%.4g MPa", x / 1e6);
  else std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

void report(const loop::CuCalibrationRequest& r, const loop::CuCalibrationOutcome& o) {
  const auto& f = o.fit;
  if (!f.value.empty()) {
    if (r.method == "surface")
      std::printf("\nfitted (%s: a response surface over %ld design points and its check, %zu trials; chi2 at the "
                  "centre %.3g -> at the solution %.3g, %ld degrees of freedom):\n",
                  f.refused ? "refused" : "solved", f.iterations, o.trials.size(), f.chi2_before, f.chi2_after, f.dof);
    else
      std::printf("\nfitted (%s after %ld iterations, %zu trials; chi2 %.3g -> %.3g, %ld degrees of freedom):\n",
                  f.converged ? "converged" : "NOT converged", f.iterations, o.trials.size(), f.chi2_before,
                  f.chi2_after, f.dof);
    for (std::size_t j = 0; j < r.free.size(); ++j) {
      const double w = r.free[j].hi - r.free[j].lo;
      const bool lo_clamped = j < f.lo95.size() && f.lo95[j] <= r.free[j].lo + 1e-9 * w;
      const bool hi_clamped = j < f.hi95.size() && f.hi95[j] >= r.free[j].hi - 1e-9 * w;
      std::printf("  %-36s %.6g  95%% [%.6g, %.6g]  (prior [%.6g, %.6g]%s%s)\n", r.free[j].key.c_str(), f.value[j],
                  j < f.lo95.size() ? f.lo95[j] : NAN, j < f.hi95.size() ? f.hi95[j] : NAN, r.free[j].lo,
                  r.free[j].hi,
                  (f.value[j] - r.free[j].lo) < 0.01 * w || (r.free[j].hi - f.value[j]) < 0.01 * w
                      ? "; AT A BOUND: the prior binds"
                      : "",
                  lo_clamped || hi_clamped ? "; the interval's end at the prior's edge is the prior, not the data" : "");
    }
    if (!f.refused && !f.reason.empty()) std::printf("  note: %s\n", f.reason.c_str());
  }
  if (!f.before.empty()) {
    std::printf("targets (measured +- sigma: model before -> after):\n");
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      const auto& t = o.targets[i];
      std::printf("  %-16s %s +- %s: %s -> %s", t.name.c_str(), show(t.name, t.measured).c_str(),
                  show(t.name, t.sigma).c_str(), show(t.name, f.before[i]).c_str(),
                  i < f.after.size() ? show(t.name, f.after[i]).c_str() : "-");
      if (i < f.after.size())
        std::printf(" (%+.1f%%)", 100 * (f.after[i] - t.measured) / t.measured);
      std::printf("\n");
    }
  }
  if (!o.own_value.empty()) {
    std::printf("as shipped (prepared with its own contact law and density limits, %s the fit):",
                o.limits_consistent ? "consistent with" : "NOT consistent with");
    for (std::size_t i = 0; i < o.targets.size(); ++i)
      std::printf(" %s %s +- %s", o.targets[i].name.c_str(), show(o.targets[i].name, o.own_value[i]).c_str(),
                  show(o.targets[i].name, o.own_se[i]).c_str());
    std::printf("\n");
  }
  for (std::size_t j = 0; j < o.scan_roughness.size(); ++j) {
    std::printf("scan along %s:", r.free[j].key.c_str());
    for (std::size_t i = 0; i < o.targets.size(); ++i)
      std::printf(" %s off a quadratic %.2f x its se", o.targets[i].name.c_str(), o.scan_roughness[j][i]);
    std::printf("\n");
  }
  if (o.size_check.particles > 0) {
    std::printf("size check at %ld particles (%ld replicas):", o.size_check.particles, o.size_check.replicas);
    for (std::size_t i = 0; i < o.targets.size(); ++i)
      std::printf(" %s %s, fit size / this %.3f [%.3f, %.3f]", o.targets[i].name.c_str(),
                  show(o.targets[i].name, o.size_check.value[i]).c_str(), o.size_check.ratio[i], o.size_check.lo[i],
                  o.size_check.hi[i]);
    std::printf("\n");
  }
  if (!o.after_fit.empty()) std::printf("after the fit: %s\n", o.after_fit.c_str());
  if (!o.material_file.empty()) std::printf("wrote %s and %s\n", r.output.c_str(), o.material_file.c_str());
}

int run(CalibrateOptions& o, int rank) {
  auto& r = o.request;
  try {
    for (const auto& f : o.free) r.free.push_back(loop::parse_free_parameter(f));
  } catch (const io::ConfigError& e) {
    if (rank == 0) std::fprintf(stderr, "liq calibrate: %s\n", e.what());
    return 2;
  }
  r.fit.step_fraction = o.step_fraction;
  r.fit.max_iterations = o.max_iterations;
  loop::CuCalibrationOutcome out;
  try {
    out = loop::run_cu_calibration(r, MPI_COMM_WORLD);
  } catch (const io::ConfigError& e) {
    if (rank == 0) std::fprintf(stderr, "liq calibrate: %s\n", e.what());
    return 2;
  }
  using Ended = loop::CuCalibrationOutcome::Ended;
  const int rc = out.ended == Ended::fitted ? 0 : out.ended == Ended::refused ? 2 : out.ended == Ended::stopped ? 6 : 3;
  // (rank 0 alone knows whether the outputs could be written; the others' 0 does not mask it)
  if (rank != 0) return rc;
  report(r, out);
  if (rc) std::fprintf(stderr, "liq calibrate: %s%s\n", rc == 2 ? "refused: " : "", out.message.c_str());
  return rc;
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto& r = o->request;
  auto* cmd = app.add_subcommand("calibrate", "fit micro-parameters to a measured monotonic CU test (under MPI)");
  cmd->add_option("--measured", r.measured, "measured data set (configs/measured/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--study", r.study, "study giving the specimen, size and packings (one condition, monotonic)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--free", o->free, "a free parameter and its prior: KEY=LO:HI or KEY=LO:HI:START (repeatable)")
      ->required();
  cmd->add_option("--set", r.fixed, "a fixed key for every trial: key.path=value (repeatable)");
  cmd->add_option("--test", r.test, "the measured test's id [its only lab monotonic_cu test]");
  cmd->add_option("--target", r.targets, "a target outcome, peak_q or initial_modulus (repeatable) [both]");
  cmd->add_option("--default-cv", r.default_cv, "a target's sd / value where the data set gives none")
      ->check(CLI::Range(1e-3, 1.0))
      ->capture_default_str();
  auto* dem = cmd->add_option("--dem-relative-density", o->dem_relative_density,
                  "the DEM specimen's Dr that stands for the lab's, in (0, 1) [the lab's Dr]");
  cmd->add_option("--step-fraction", o->step_fraction, "finite-difference step in prior widths (>= 0.05)")
      ->check(CLI::Range(0.05, 0.25))
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "of the minimiser")->check(CLI::Range(1, 200))->capture_default_str();
  cmd->add_option("--method", r.method,
                  "lm: trust-region fit (a model smooth in its parameters); surface: a response surface over a 3^k "
                  "design (a stiffness that re-prepares the packings)")
      ->check(CLI::IsMember({"lm", "surface"}))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->capture_default_str();
  cmd->add_option("--surface-span", r.surface_span, "the surface design's half-span in prior widths")
      ->check(CLI::Range(0.05, 0.5))
      ->capture_default_str();
  cmd->add_option("--surface-curved", r.surface_curved,
                  "a free key along which each target's log also has a square term (repeatable)");
  cmd->add_option("--max-rounds", r.max_rounds, "fits with re-measured density limits")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  cmd->add_option("--scan", r.scan_points, "points of the objective along each free direction at the solution (>= 5; 0 none)")
      ->check(CLI::Range(0, 50));
  cmd->add_option("--scan-span", r.scan_span, "the scan's half-span in prior widths")
      ->check(CLI::Range(0.01, 0.5))
      ->capture_default_str();
  cmd->add_option("--check-particles", r.check_particles, "run the solution again at this periodic size (0: no)")
      ->check(CLI::Range(0L, 10000000L));
  cmd->add_option("-o,--output", r.output, "calibration HDF5 record; replicas in <output>.replicas/")->capture_default_str();
  cmd->add_flag("--freeze-preparation", r.freeze_preparation,
                "prepare every trial's packing with the start point's sliding and rolling law (one packing "
                "sheared at every trial; the fit then describes that packing, not the material as shipped)");
  cmd->add_flag("--resume", r.resume, "reuse the finished replicas of an earlier run of this calibration");
  cmd->add_flag("-q,--quiet", r.quiet, "no trial lines");
  cmd->add_option("--watchdog", r.watchdog, "a replica that shows no progress this long (s) fails as hung")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([o, dem] {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    lab::install_stop_handlers();
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    auto& r = o->request;
    if (dem->count()) r.dem_relative_density = o->dem_relative_density;
    // Every option that changes the fit (not --resume, -q or the watchdog).
    char b[256];
    r.command_line = "liq calibrate --measured " + r.measured + " --study " + r.study;
    for (const auto& f : o->free) r.command_line += " --free " + f;
    for (const auto& s : r.fixed) r.command_line += " --set " + s;
    for (const auto& t : r.targets) r.command_line += " --target " + t;
    if (!r.test.empty()) r.command_line += " --test " + r.test;
    if (r.dem_relative_density) {
      std::snprintf(b, sizeof b, " --dem-relative-density %g", *r.dem_relative_density);
      r.command_line += b;
    }
    std::snprintf(b, sizeof b, " --default-cv %g --step-fraction %g --max-iterations %ld --max-rounds %ld", r.default_cv,
                  o->step_fraction, o->max_iterations, r.max_rounds);
    r.command_line += b;
    if (r.scan_points) r.command_line += " --scan " + std::to_string(r.scan_points) + " --scan-span " + std::to_string(r.scan_span);
    if (r.check_particles) r.command_line += " --check-particles " + std::to_string(r.check_particles);
    if (r.freeze_preparation) r.command_line += " --freeze-preparation";
    if (r.method != "lm") {
      std::snprintf(b, sizeof b, " --method %s --surface-span %g", r.method.c_str(), r.surface_span);
      r.command_line += b;
      for (const auto& k : r.surface_curved) r.command_line += " --surface-curved " + k;
    }
    r.command_line += " -o " + r.output;
    int rc = provided < MPI_THREAD_FUNNELED ? 5 : run(*o, rank);
    ensemble::sleeping_barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
