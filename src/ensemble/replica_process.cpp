#include "ensemble/replica_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lab/stop_request.hpp"

extern char** environ;

namespace liq::ensemble {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The child's last line of output (a progress line rewritten with '\r' counts as its last part).
std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size <= 0) return "";
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(std::size_t(size - from), '\0');
  in.read(tail.data(), std::streamsize(tail.size()));
  const auto end = tail.find_last_not_of("\n\r ");
  if (end == std::string::npos) return "";
  const auto start = tail.find_last_of("\n\r", end);
  return tail.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

}  // namespace

ProcessOutcome run_replica_process(const std::string& base, const std::vector<std::string>& overrides,
                                   const ReplicaStore& store, const std::string& id,
                                   const ProcessSettings& settings) {
  ProcessOutcome out;
  // The running executable itself (not the path it came from, which a rebuild may replace):
  // every replica of a study runs the same build, and its checkpoints stay valid.
  const std::string file = store.path(id), log = file + ".log", exe = "/proc/self/exe";
  std::vector<std::string> args = {"liq", "run", base};
  for (const auto& o : overrides) args.insert(args.end(), {"--set", o});
  args.insert(args.end(), {"-o", file, "--seal-id", id, "--checkpoint-every", num(settings.checkpoint_every),
                           "--resume", "--heartbeat-fd", "3"});
  if (settings.threads > 1) args.insert(args.end(), {"--threads", std::to_string(settings.threads)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int beat[2];
  if (::pipe2(beat, O_CLOEXEC) != 0) {
    out.detail = std::string("cannot create a pipe: ") + std::strerror(errno);
    return out;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, beat[1], 3);  // the copy at 3 stays open across exec
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  // Appended: a resumed replica's log keeps the lines of its earlier attempts.
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // The stop signals start blocked: one that arrives before the child's handlers exist waits
  // for them (liq run unblocks them once installed) instead of killing it. All others are
  // unblocked (MPI's threads may block some) and at their default action.
  sigset_t stops, defaults;
  sigemptyset(&stops);
  sigaddset(&stops, SIGTERM);
  sigaddset(&stops, SIGUSR1);
  sigemptyset(&defaults);
  for (int s : {SIGTERM, SIGUSR1, SIGPIPE, SIGINT}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attr, &stops);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const auto t0 = Clock::now();
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(beat[1]);
  if (rc != 0) {
    ::close(beat[0]);
    out.detail = "cannot start " + exe + " (a replica process): " + std::strerror(rc);
    return out;
  }

  // Wait, watching the heartbeat and passing a stop request on.
  auto last_beat = Clock::now();
  bool forwarded = false, killed = false, open = true;
  int status = 0;
  for (;;) {
    if (open) {
      pollfd p{beat[0], POLLIN, 0};
      if (::poll(&p, 1, 200) > 0) {
        char buf[64];
        const ssize_t n = ::read(beat[0], buf, sizeof buf);
        if (n > 0) last_beat = Clock::now();
        if (n == 0) open = false;  // the child has closed it: it is ending
      }
    } else {
      ::usleep(20000);
    }
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      out.detail = std::string("lost its replica process: ") + std::strerror(errno);
      return out;
    }
    if (!forwarded && lab::stop_requested()) {
      ::kill(pid, SIGTERM);
      forwarded = true;
    }
    const double quiet = std::chrono::duration<double>(Clock::now() - last_beat).count();
    if (!killed && settings.watchdog_seconds > 0 && quiet > settings.watchdog_seconds) {
      ::kill(pid, SIGKILL);
      killed = true;
    }
  }
  ::close(beat[0]);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  const std::string last = last_line(log);
  const bool signalled = WIFSIGNALED(status);
  if (killed && signalled && WTERMSIG(status) == SIGKILL) {
    out.kind = ProcessOutcome::hung;
    out.detail = "hung: no sign of progress for " + num(settings.watchdog_seconds) +
                 " s (the watchdog ended it); last output: \"" + last + "\"; log: " + log;
  } else if (signalled && forwarded && (WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGUSR1)) {
    out.kind = ProcessOutcome::interrupted;  // stopped before it could checkpoint: runs again
  } else if (signalled) {
    const int sig = WTERMSIG(status);
    out.kind = ProcessOutcome::crashed;
    out.detail = "crashed: signal " + std::to_string(sig) + " (" + strsignal(sig) + "); last output: \"" + last +
                 "\"; log: " + log;
  } else {
    const int code = WEXITSTATUS(status);
    if ((code == 0 || code == 3) && store.has(id))
      out.kind = ProcessOutcome::stored;
    else if (code == 6)
      out.kind = ProcessOutcome::interrupted;
    else if (code == 2)
      out.kind = ProcessOutcome::bad_config;
    else if (code == 4)
      out.kind = ProcessOutcome::not_stored;
    else
      out.kind = ProcessOutcome::crashed;
    if (out.kind != ProcessOutcome::stored && out.kind != ProcessOutcome::interrupted)
      out.detail = "exited with code " + std::to_string(code) + ": \"" + last + "\"; log: " + log;
  }
  if (out.kind == ProcessOutcome::stored && WEXITSTATUS(status) == 0) fs::remove(log);
  if (out.kind == ProcessOutcome::crashed || out.kind == ProcessOutcome::hung)
    fs::remove(store.checkpoint_path(id));  // a rerun (--retry-failed) starts afresh
  return out;
}

}  // namespace liq::ensemble
