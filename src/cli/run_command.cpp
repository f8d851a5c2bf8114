// `liq run CONFIG -o replica.h5 [--set key.path=value ...] [--checkpoint-every K] [--resume]`:
// one virtual triaxial test end to end (issue 3). Information and progress go to stderr; the
// last stdout line is the result. In the cyclic stage a checkpoint (<output>.checkpoint) is
// written every K cycles and on SIGTERM or SIGUSR1, which then end the run with exit code 6;
// --resume continues from it (issue 13).
#include <pthread.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli/commands.hpp"
#include "ensemble/identity.hpp"
#include "io/config_reader.hpp"
#include "io/replica_spec.hpp"
#include "lab/replica.hpp"
#include "lab/replica_file.hpp"
#include "lab/stage_cost.hpp"
#include "lab/stop_request.hpp"

namespace liq::cli {
namespace {

struct RunOptions {
  std::string config;
  std::string output = "replica.h5";
  std::vector<std::string> overrides;
  bool quiet = false;
  double checkpoint_every = 0;
  bool resume = false;
  std::string seal_id;    // seal the output as a store's file of this replica id
  int heartbeat_fd = -1;  // write a byte here every second in which the replica progressed
  int threads = 1;
};

// Signs of life for a watching parent (liq ensemble's watchdog): a byte on `fd` every second
// in which the replica's loops have polled (lab/stop_request.hpp), none while it is stuck.
class Heartbeat {
 public:
  explicit Heartbeat(int fd) : fd_(fd) {
    if (fd_ < 0) return;
    std::signal(SIGPIPE, SIG_IGN);  // a parent gone is a failed write, not a death
    thread_ = std::thread([this] { beat(); });
  }
  ~Heartbeat() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  void beat() {
    long seen = -1;
    std::unique_lock lock(m_);
    while (!cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; })) {
      const long now = lab::polls();
      if (now != seen && ::write(fd_, "b", 1) < 0) {
        lab::request_stop(SIGTERM);  // the parent is gone: checkpoint and stop
        return;
      }
      seen = now;
    }
  }
  int fd_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

// Progress on stderr: one line rewritten in place on a terminal, a line every ~10 s otherwise.
class StderrProgress : public lab::Progress {
 public:
  explicit StderrProgress(bool quiet) : quiet_(quiet), tty_(::isatty(2)) {}
  void info(const std::string& s) override {
    if (quiet_) return;
    end_line();
    std::fprintf(stderr, "%s\n", s.c_str());
  }
  void tick(const std::string& stage, double cycle, double ru, double eps_a, double elapsed,
            double remaining) override {
    if (quiet_) return;
    if (!tty_ && elapsed - last_ < 10) return;
    last_ = elapsed;
    char finish[48] = "to finish: no estimate yet";
    if (remaining >= 0) std::snprintf(finish, sizeof finish, "to finish <= %.0f s", remaining);
    std::fprintf(stderr, "%s%s cycle %.2f  ru %.3f  eps_a %.4f  elapsed %.0f s  %s%s",
                 tty_ ? "\r" : "", stage.c_str(), cycle, ru, eps_a, elapsed, finish,
                 tty_ ? "   " : "\n");
    open_ = tty_;
  }
  void end_line() {
    if (open_) std::fputc('\n', stderr);
    open_ = false;
  }

 private:
  bool quiet_, tty_, open_ = false;
  double last_ = -1e9;
};

std::string count(double n) {
  if (n < 0) return "none";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", n);
  return b;
}

int run(const RunOptions& o) {
  lab::install_stop_handlers();
  // A replica process of liq ensemble starts with the stop signals blocked (until now, when
  // their handlers exist), and stops when its parent dies rather than run on unwatched.
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGTERM);
  sigaddset(&stops, SIGUSR1);
  pthread_sigmask(SIG_UNBLOCK, &stops, nullptr);
  if (o.heartbeat_fd >= 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() == 1) lab::request_stop(SIGTERM);  // the parent is gone already
  }
  io::ReplicaSpec spec;
  try {
    spec = io::read_replica_spec(o.config, o.overrides);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liq run: %s\n", e.what());
    return 2;
  }
  // A replica process resolves its config again from the files its study named; the id it
  // seals under is what the study's plan resolved. Should a file have changed in between, the
  // result would be stored under the id of other inputs: refuse instead.
  if (!o.seal_id.empty())
    if (const std::string id = ensemble::replica_id(spec); id != o.seal_id) {
      std::fprintf(stderr,
                   "liq run: %s with these --set keys resolves to replica %s, not %s, the id its study planned: "
                   "a config or material file changed since the study started; rerun the study\n",
                   o.config.c_str(), id.c_str(), o.seal_id.c_str());
      return 2;
    }
  StderrProgress progress(o.quiet);
  const lab::CheckpointSettings checkpoints{o.output + ".checkpoint", o.checkpoint_every, o.resume};
  lab::ReplicaResult r;
  {
    const Heartbeat heartbeat(o.heartbeat_fd);
    r = lab::run_replica(spec, progress, checkpoints);
  }
  progress.end_line();
  if (!o.quiet && r.status != "interrupted") std::fprintf(stderr, "%s\n", lab::cost_line(r).c_str());
  if (r.status == "interrupted") {
    std::fprintf(stderr, "liq run: %s; to continue, run the same command with --resume\n", r.reason.c_str());
    return 6;
  }
  try {
    lab::write_replica_file(o.output, spec, r, o.seal_id);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liq run: cannot write %s: %s\n", o.output.c_str(), e.what());
    return 4;
  }
  std::fprintf(stderr, "wrote %s (%.1f s, %ld particles)\n", o.output.c_str(), r.wall_seconds, r.particles);
  std::remove(checkpoints.path.c_str());  // the result is whole: its checkpoint is of no more use
  if (r.status != "ok") {
    std::printf("status=failed reason=\"%s\"\n", r.reason.c_str());
    return 3;
  }
  if (spec.loading.test == "monotonic") {
    std::printf("peak_q=%.6g initial_modulus=%.6g eps_a=%.4f du_end=%.6g\n", r.peak_q, r.initial_modulus,
                r.series.empty() ? 0.0 : r.series.back().eps_a, r.series.empty() ? 0.0 : r.series.back().du);
    return 0;
  }
  std::printf("N_L=%.2f ru_peak=%.3f liquefied=%d censored=%d flow_first_load=%d primary=%s N_ru=%s "
              "N_double_amplitude=%s N_single_amplitude=%s N_peak_strain=%s\n",
              r.N_L, r.ru_peak, int(r.liquefied), int(r.censored), int(r.flow_first_load), r.primary.c_str(),
              count(r.N_ru).c_str(),
              count(r.N_double_amplitude).c_str(), count(r.N_single_amplitude).c_str(),
              count(r.N_peak_strain).c_str());
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "one virtual triaxial test (a replica) end to end");
  cmd->add_option("config", o->config, "replica config (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "replica HDF5 file to write");
  cmd->add_option("--set", o->overrides, "override a config key: key.path=value (repeatable)");
  cmd->add_flag("-q,--quiet", o->quiet, "no information or progress lines");
  cmd->add_option("--checkpoint-every", o->checkpoint_every,
                  "cycles between checkpoints of the cyclic stage, to <output>.checkpoint (0: only on "
                  "SIGTERM or SIGUSR1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", o->resume, "continue from <output>.checkpoint if it holds this replica's checkpoint");
  cmd->add_option("--seal-id", o->seal_id, "seal the output as a study store's file of this replica id (liq ensemble)");
  cmd->add_option("--heartbeat-fd", o->heartbeat_fd,
                  "write a byte to this descriptor every second the replica progresses (liq ensemble's watchdog)");
  cmd->add_option("--threads", o->threads,
                  "threads for the pair loop and the integrator (the same bits for any number; "
                  "worth it from a few thousand spheres)")
      ->check(CLI::Range(1, 256));
  cmd->callback([o] {
    dem::System::set_default_threads(o->threads);
    const int rc = run(*o);
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
