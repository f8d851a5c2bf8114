#pragma once
// One replica in a child process: this executable's `liq run`, started with posix_spawn (rank 0
// is multithreaded with MPI initialised, where a bare fork() is unsafe). A crash of the
// replica's code (SIGSEGV, an abort in a library) then ends the child, not the rank: it is
// recorded as a failed replica with its signal, and the rank goes on. The child writes the
// store's sealed file itself and its checkpoints next to it; its stderr goes to <id>.log in
// the store (kept when the replica did not finish well). A watchdog ends a child that shows no
// sign of life (lab/stop_request.hpp: its loops poll at least every thousand steps; the child
// reports once a second) for `watchdog_seconds`: a hung replica (GrainLearning issue 56) fails
// as `hung` instead of stalling the study. A stop request of this process (a signal, the wall
// time) is passed on to the child as SIGTERM: it checkpoints and ends as interrupted.
#include <string>
#include <vector>

#include "ensemble/replica_store.hpp"

namespace liq::ensemble {

struct ProcessSettings {
  double checkpoint_every = 0;    // cycles
  double watchdog_seconds = 0;    // 0 = no watchdog
  int threads = 1;                // liq run --threads
};

struct ProcessOutcome {
  // not_started: no process (the system refused one); nothing is stored and it runs again.
  enum Kind { stored, not_stored, interrupted, bad_config, crashed, hung, not_started };
  Kind kind = not_started;
  std::string detail;    // why, for the failed ones (a signal, the child's last line)
  double seconds = 0;    // wall time from spawn to exit
};

ProcessOutcome run_replica_process(const std::string& base, const std::vector<std::string>& overrides,
                                   const ReplicaStore& store, const std::string& id,
                                   const ProcessSettings& settings);

}  // namespace liq::ensemble
