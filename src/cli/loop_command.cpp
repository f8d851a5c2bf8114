// `mpirun -np K liq loop --measured M.yaml --study S.yaml [-o loop.h5]` (issue 16): the model on
// a measured set's cyclic conditions, the residual's pattern, each candidate effect's signature
// on the same packings, the verdict, the winner added and run again (loop/loop_run). Prints the
// residuals, the tests, the candidates' scores and per condition measured / before / after; its
// last line is `effect=<name|none|ambiguous|unexplained> magnitude=<x> rmse_log_before=<a>
// rmse_log_after=<b> loco_rmse_log=<c>`.
// Exit codes: 0 judged (any verdict), 2 bad input, 3 failed, 6 stopped (resume with --resume).
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include "cli/commands.hpp"
#include "ensemble/scheduler.hpp"
#include "io/config_reader.hpp"
#include "lab/stop_request.hpp"
#include "loop/loop_run.hpp"

namespace liq::cli {
namespace {

void print_verdict(const loop::Verdict& v) {
  std::printf("residual pattern (GLS; Holm over %zu tests):\n", v.diagnosis.tests.size());
  for (const auto& t : v.diagnosis.tests)
    std::printf("  %-13s %+.3f +- %.3f  z %+.2f  p %.3g  Holm p %.3g%s\n", t.name.c_str(), t.estimate, t.se, t.z, t.p,
                t.p_holm, t.rejected ? "  significant" : "");
  std::printf("candidates (AICc; the generic term, level + %zu slopes: %.2f):\n",
              v.discrepancy.terms.empty() ? 0 : v.discrepancy.terms.size() - 1, v.discrepancy.aicc);
  for (const auto& c : v.candidates)
    std::printf("  %-17s magnitude %-11.4g prior [%.4g, %.4g]  AICc %8.2f%s%s  (needed without bounds %.4g)\n",
                c.name.c_str(), c.magnitude, c.prior_lo, c.prior_hi, c.aicc, c.explains ? "" : "  leaves a residual",
                c.at_bound ? "  at a bound" : "", c.needed);
  std::printf("verdict: %s", v.kind.c_str());
  for (std::size_t k = 0; k < v.names.size(); ++k) std::printf("%s%s", k ? ", " : " ", v.names[k].c_str());
  std::printf(" (%s)\n", v.reason.c_str());
}

int run(const loop::LoopRequest& r, int rank) {
  loop::LoopOutcome out;
  try {
    out = loop::run_loop(r, MPI_COMM_WORLD);
  } catch (const io::ConfigError& e) {
    if (rank == 0) std::fprintf(stderr, "liq loop: %s\n", e.what());
    return 2;
  }
  using Ended = loop::LoopOutcome::Ended;
  const int rc = out.ended == Ended::finished ? 0 : out.ended == Ended::refused ? 2 : out.ended == Ended::stopped ? 6 : 3;
  if (rank != 0) return rc;
  if (rc) {
    std::fprintf(stderr, "liq loop: %s\n", out.message.c_str());
    return rc;
  }
  print_verdict(out.verdict);
  std::printf("with sigma_lnN %.2g for the lab: %s", r.sensitivity_sigma, out.sensitivity.kind.c_str());
  for (const auto& n : out.sensitivity.names) std::printf(" %s", n.c_str());
  std::printf("\nper condition (N_L, cycles: measured; model before [95%%]; after [95%%]):\n");
  for (const auto& c : out.conditions) {
    std::printf("  %-12s %8.3g  %8.3g [%.3g, %.3g]  %8.3g [%.3g, %.3g]%s%s\n", c.id.c_str(), c.N_measured, c.before,
                c.before_lo, c.before_hi, c.after, c.after_lo, c.after_hi, c.why.empty() ? "" : "  ", c.why.c_str());
  }
  if (r.null_draws > 0) {
    std::printf("null draws (%ld, residuals from N(0, V), signatures redrawn):", r.null_draws);
    for (const auto& [k, n] : out.null_verdicts) std::printf(" %s %ld", k.c_str(), n);
    std::printf("; an effect added in %ld (Clopper-Pearson 95%% upper %.3f)\n",
                out.null_verdicts.count("effect") ? out.null_verdicts.at("effect") : 0L, out.null_effect_upper);
  }
  std::printf("RMSE of ln N_L %.4f -> %.4f; mean |relative error| %.3f -> %.3f; leave-one-condition-out %.4f\n",
              out.rmse_before, out.rmse_after, out.mre_before, out.mre_after, out.loco_rmse);
  std::printf("not yet in the loop: re-calibration of the base parameters at each magnitude, the calibration's "
              "uncertainty (no calibrated material)%s\n",
              r.offset_sd == 0 && r.offset == 0 ? ", a measured periodic-to-cylinder offset (--specimen-offset)" : "");
  std::printf("wrote %s\n%s\n", r.output.c_str(), out.last_line.c_str());
  return 0;
}

}  // namespace

void add_loop_command(CLI::App& app) {
  auto r = std::make_shared<loop::LoopRequest>();
  auto offset = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("loop", "trace the residual against measured N_L to an effect the model lacks (under MPI)");
  cmd->add_option("--measured", r->measured, "measured data set (configs/measured/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--study", r->study, "study giving the base config, the specimen, its size and packings")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", r->fixed, "a key for every replica: key.path=value (repeatable)");
  cmd->add_option("--candidate", r->candidates,
                  "a candidate effect (repeatable) [every one the base can carry]: rate_friction, fluid_drag, "
                  "partial_drainage, compressibility, hertz_mindlin");
  cmd->add_option("--prior", r->priors, "a wider prior given to the loop: NAME=LO:HI (repeatable)");
  cmd->add_option("--test", r->tests, "a measured test id (repeatable) [every cyclic N_L of --source]");
  cmd->add_option("--source", r->source, "which outcomes: lab (and synthetic) or model")
      ->check(CLI::IsMember({"lab", "model"}))
      ->capture_default_str();
  cmd->add_option("--magnitudes", r->magnitudes, "per candidate, other than its null")->check(CLI::Range(1, 10))->capture_default_str();
  cmd->add_option("--packings", r->packings, "packings per condition [the study's]")->check(CLI::Range(1L, 100000L));
  cmd->add_option("--lab-sigma", r->lab_sigma, "the lab's scatter of ln N_L for every condition [the data set's]")
      ->check(CLI::Range(0.01, 3.0));
  cmd->add_option("--sensitivity-sigma", r->sensitivity_sigma, "the verdict again with this lab scatter")
      ->check(CLI::Range(0.01, 3.0))
      ->capture_default_str();
  cmd->add_option("--specimen-offset", *offset, "MEAN:SD, ln N_L of the lab's specimen minus the model's (systematic)");
  cmd->add_option("--margin", r->margin, "AICc margin")->check(CLI::Range(0.0, 20.0))->capture_default_str();
  cmd->add_option("--alpha", r->alpha, "family-wise level of the residual tests")->check(CLI::Range(1e-4, 0.5))->capture_default_str();
  cmd->add_option("--null-draws", r->null_draws,
                  "the null case by parametric bootstrap: judge this many residuals drawn from N(0, V) with the "
                  "signatures redrawn from their noise")
      ->check(CLI::Range(0L, 1000000L));
  cmd->add_option("--null-seed", r->null_seed, "seed of the null draws")->check(CLI::Range(1L, 1000000000L))->capture_default_str();
  cmd->add_option("-o,--output", r->output, "loop HDF5 record; replicas in <output>.replicas/")->capture_default_str();
  cmd->add_option("--store", r->store, "the replica store [<output stem>.replicas/]; loops on one study and conditions may share one");
  cmd->add_flag("--resume", r->resume, "reuse the finished replicas of an earlier run of this loop (or of its store)");
  cmd->add_flag("-q,--quiet", r->quiet, "no progress lines");
  cmd->add_option("--watchdog", r->watchdog, "a replica that shows no progress this long (s) fails as hung")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([r, offset] {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    lab::install_stop_handlers();
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    int rc = 0;
    if (!offset->empty()) {
      const auto colon = offset->find(':');
      try {
        if (colon == std::string::npos) throw std::invalid_argument("no colon");
        r->offset = std::stod(offset->substr(0, colon));
        r->offset_sd = std::stod(offset->substr(colon + 1));
        if (!(r->offset_sd >= 0) || !std::isfinite(r->offset)) throw std::invalid_argument("range");
      } catch (const std::exception&) {
        if (rank == 0) std::fprintf(stderr, "liq loop: --specimen-offset %s: expected MEAN:SD (ln N_L, SD >= 0)\n", offset->c_str());
        rc = 2;
      }
    }
    r->command_line = "liq loop --measured " + r->measured + " --study " + r->study;
    for (const auto& s : r->fixed) r->command_line += " --set " + s;
    for (const auto& s : r->candidates) r->command_line += " --candidate " + s;
    for (const auto& s : r->priors) r->command_line += " --prior " + s;
    for (const auto& s : r->tests) r->command_line += " --test " + s;
    r->command_line += " --source " + r->source + " --magnitudes " + std::to_string(r->magnitudes);
    if (r->packings) r->command_line += " --packings " + std::to_string(r->packings);
    if (!std::isnan(r->lab_sigma)) r->command_line += " --lab-sigma " + std::to_string(r->lab_sigma);
    if (!offset->empty()) r->command_line += " --specimen-offset " + *offset;
    if (r->null_draws) r->command_line += " --null-draws " + std::to_string(r->null_draws) + " --null-seed " + std::to_string(r->null_seed);
    r->command_line += " -o " + r->output;
    if (rc == 0) rc = provided < MPI_THREAD_FUNNELED ? 5 : run(*r, rank);
    ensemble::sleeping_barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
