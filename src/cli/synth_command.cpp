// `mpirun -np K liq synth --study S.yaml [--effect NAME=VALUE] [--set KEY=VALUE]... [--noise SIGMA]
// [--seed K] -o M.yaml` (issue 16, item 2): a measured data set made by the model with an effect
// the file does not declare, on packings disjoint from the study's own (loop/synth).
// Exit codes: 0 written, 2 bad input, 3 failed (no condition with an estimate), 6 stopped.
#include <mpi.h>

#include <cstdio>

#include "cli/commands.hpp"
#include "ensemble/scheduler.hpp"
#include "io/config_reader.hpp"
#include "lab/stop_request.hpp"
#include "loop/synth.hpp"

namespace liq::cli {

void add_synth_command(CLI::App& app) {
  auto r = std::make_shared<loop::SynthRequest>();
  auto* cmd = app.add_subcommand("synth", "make a measured data set with the model and an undeclared effect (under MPI)");
  cmd->add_option("--study", r->study, "study giving the conditions (factors), the specimen and the packings")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--effect", r->effect, "a loop candidate at a magnitude, NAME=VALUE (liq loop --help lists them)");
  cmd->add_option("--set", r->fixed, "a key for every replica: key.path=value (repeatable)");
  cmd->add_option("--noise", r->noise, "sigma of ln N_L added to each condition")->check(CLI::Range(0.0, 3.0))->capture_default_str();
  cmd->add_option("--seed", r->seed, "K: the noise's seed and the packings'")->check(CLI::Range(1L, 1000000000L))->capture_default_str();
  cmd->add_option("--packings", r->packings, "packings per condition [the study's]")->check(CLI::Range(1L, 100000L));
  cmd->add_option("-o,--output", r->output, "the data set (YAML); the ensemble in <stem>.study.h5")->capture_default_str();
  cmd->add_flag("--resume", r->resume, "reuse the finished replicas of an earlier run");
  cmd->add_flag("-q,--quiet", r->quiet, "no progress lines");
  cmd->add_option("--watchdog", r->watchdog, "a replica that shows no progress this long (s) fails as hung")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->callback([r] {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    lab::install_stop_handlers();
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    int rc = 0;
    if (provided < MPI_THREAD_FUNNELED) rc = 5;
    else try {
      const loop::SynthOutcome out = loop::run_synth(*r, MPI_COMM_WORLD);
      using Ended = loop::SynthOutcome::Ended;
      rc = out.ended == Ended::finished ? 0 : out.ended == Ended::refused ? 2 : out.ended == Ended::stopped ? 6 : 3;
      if (rank == 0) {
        for (const auto& d : out.dropped) std::printf("left out %s\n", d.c_str());
        if (rc) std::fprintf(stderr, "liq synth: %s\n", out.message.c_str());
        else std::printf("wrote %s (%ld conditions; realised noise rms %.4f in ln N_L)\n", r->output.c_str(),
                         out.written, out.noise_rms);
      }
    } catch (const io::ConfigError& e) {
      if (rank == 0) std::fprintf(stderr, "liq synth: %s\n", e.what());
      rc = 2;
    }
    // rank 0 alone knows whether the file was written
    long shared = rc;
    MPI_Bcast(&shared, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    rc = int(shared);
    ensemble::sleeping_barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
