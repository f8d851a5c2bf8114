// `mpirun -np K liq ensemble STUDY.yaml -o study.h5 [--resume]`: a whole study (issue 4), with
// checkpoints, a wall-time limit and SIGTERM/SIGUSR1 stopping it cleanly (issue 13).
// Every rank reads the study and builds the same plan; the run itself is ensemble::run_study;
// this file is its messages and exit codes.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "cli/commands.hpp"
#include "cli/summary_table.hpp"
#include "ensemble/plan.hpp"
#include "ensemble/study_run.hpp"
#include "io/study_spec.hpp"
#include "lab/stop_request.hpp"

namespace liq::cli {
namespace {

struct EnsembleOptions {
  std::string study;
  std::string output = "study.h5";
  bool resume = false, quiet = false, dry_run = false, retry_failed = false;
  double checkpoint_every = 0;
  double wall_time = 0;  // s; 0 = none
  double watchdog = 1800;  // s
  int threads = 1;
};

// What a study would run, before anyone spends a cluster allocation on it.
void print_plan(const ensemble::StudyPlan& plan) {
  std::set<std::string> ids;
  for (const auto& t : plan.tasks)
    if (t.packing < plan.first_stage) ids.insert(t.id);
  std::printf("%s: %zu conditions x %ld replicas%s = %zu distinct replicas (equal resolved inputs run once)\n",
              plan.study.name.c_str(), plan.conditions.size(), plan.first_stage,
              plan.study.precision.enabled ? " (pilots; up to max_replicas after them)" : "", ids.size());
  for (const auto& c : plan.conditions) {
    std::printf("%4ld  %-12s CSR %.4g  q_s/sigma3 %.3g  Dr %.3g  f %.3g Hz  limit %ld", c.index + 1,
                c.waveform.c_str(), c.csr, c.static_ratio, c.Dr, c.frequency, c.cycle_limit);
    for (const auto& [k, v] : c.values) std::printf("  %s=%s", k.c_str(), v.c_str());
    std::printf("\n");
  }
}

int run(const EnsembleOptions& o, int rank, int size) {
  ensemble::StudyPlan plan;
  try {
    plan = ensemble::make_plan(io::read_study_spec(o.study));
  } catch (const std::exception& e) {
    if (rank == 0) std::fprintf(stderr, "liq ensemble: %s\n", e.what());
    return 2;
  }
  if (o.dry_run) {
    if (rank == 0) print_plan(plan);
    return 0;
  }
  const ensemble::StudyRun r = ensemble::run_study(
      plan, {o.output, "", o.resume, {o.quiet, o.checkpoint_every, o.retry_failed, o.watchdog, o.threads}}, MPI_COMM_WORLD);
  using Ended = ensemble::StudyRun::Ended;
  if (rank != 0) return r.ended == Ended::finished ? 0 : r.ended == Ended::refused ? 2 : r.ended == Ended::stopped ? 6 : 4;
  switch (r.ended) {
    case Ended::refused:
      std::fprintf(stderr,
                   "liq ensemble: %s holds %ld finished replicas of an earlier run; pass --resume to keep "
                   "them (finished ids are never rerun) or remove the directory to start over\n",
                   r.store_dir.c_str(), r.held);
      return 2;
    case Ended::stopped:
      std::fprintf(stderr,
                   "liq ensemble: stopped by %s: %ld replicas finished now, %ld stopped (with a checkpoint in %s "
                   "if they had reached their cyclic stage); the study is not finished; to continue, run the "
                   "same command with --resume\n",
                   r.report.stopped_by.c_str(), r.report.computed, r.report.interrupted, r.store_dir.c_str());
      return 6;
    case Ended::not_written:
      std::fprintf(stderr, "liq ensemble: cannot write %s: %s\n", o.output.c_str(), r.message.c_str());
      return 4;
    case Ended::finished:
      break;
  }
  std::fprintf(stderr,
               "wrote %s: %ld replicas in use (%ld distinct: %ld reused, %ld computed now, %ld failed), "
               "%.1f s on %d ranks\n",
               o.output.c_str(), r.report.needed, r.report.distinct, r.report.reused, r.report.computed,
               r.report.failed, r.report.wall_seconds, size);
  try {
    std::fputs(summary_table(o.output, false).c_str(), stdout);
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liq ensemble: cannot read back %s: %s\n", o.output.c_str(), e.what());
    return 4;
  }
  return 0;
}

}  // namespace

void add_ensemble_command(CLI::App& app) {
  auto o = std::make_shared<EnsembleOptions>();
  auto* cmd = app.add_subcommand("ensemble", "run a study (many replicas) under MPI and summarize it");
  cmd->add_option("study", o->study, "study definition (YAML, ensembles/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "study HDF5 file; replicas go to <output>.replicas/");
  cmd->add_flag("--resume", o->resume, "keep the finished replicas in the store and run the rest");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress lines");
  cmd->add_flag("--dry-run", o->dry_run, "print the conditions and replica count, run nothing");
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "cycles between each replica's checkpoints (0: only on SIGTERM, SIGUSR1 or the wall time)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--wall-time", o->wall_time,
                  "stop cleanly after this long (s, or with a unit: 90m, 2h): running replicas "
                  "checkpoint, exit code 6, continue with --resume")
      ->transform(CLI::AsNumberWithUnit(std::map<std::string, double>{{"s", 1}, {"m", 60}, {"h", 3600}},
                                        CLI::AsNumberWithUnit::CASE_SENSITIVE))
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--watchdog", o->watchdog,
                  "a replica that shows no progress this long (s, or 30m, 1h) fails as hung; 0: never")
      ->transform(CLI::AsNumberWithUnit(std::map<std::string, double>{{"s", 1}, {"m", 60}, {"h", 3600}},
                                        CLI::AsNumberWithUnit::CASE_SENSITIVE))
      ->check(CLI::NonNegativeNumber)
      ->default_str("30m");
  cmd->add_option("--threads", o->threads,
                  "threads within each replica (liq run --threads): ranks x threads cores; the "
                  "results are the same bits for any number")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--retry-failed", o->retry_failed, "with --resume: run the stored replicas that failed again");
  cmd->callback([o] {
    int provided = 0;
    const auto started = std::chrono::steady_clock::now();
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    lab::install_stop_handlers();  // after MPI's own
    if (o->wall_time > 0)
      lab::set_deadline(started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(o->wall_time)));
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    int rc = provided < MPI_THREAD_FUNNELED ? 5 : run(*o, rank, size);
    if (rc == 5 && rank == 0) std::fprintf(stderr, "liq ensemble: this MPI cannot host a worker thread\n");
    ensemble::sleeping_barrier(MPI_COMM_WORLD);  // the others sleep while rank 0 writes
    MPI_Finalize();
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
