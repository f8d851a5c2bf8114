#pragma once
// MPI scheduling of a study's replicas (DESIGN.md section 5). Each replica runs in a child
// process (replica_process.hpp), so a crash of its code fails that replica, not the rank. Every rank computes: rank 0's
// main thread only schedules (it sleeps between polls) while a worker thread of rank 0 runs
// replicas like every other rank. Dynamic: a rank asks for work when it is free and gets the
// longest expected replica left (costs vary forty-fold; a condition's measured times replace
// the prior once it has any). A waiting rank sleeps, it never spins. Replicas already in the
// store (a resumed study) and replicas whose id another one already has are not run again.
#include <mpi.h>

#include <string>

#include "ensemble/plan.hpp"
#include "ensemble/replica_store.hpp"

namespace liq::ensemble {

struct EnsembleReport {
  long needed = 0;    // replicas the study's conditions use (after precision decisions)
  long distinct = 0;  // distinct ids among them (equal resolved inputs run once)
  long reused = 0;    // already in the store when this run started
  long computed = 0;  // run by this invocation
  long failed = 0;    // status failed (among the distinct)
  long interrupted = 0;  // stopped on request (a signal, the wall time), checkpointed, not stored
  std::string stopped_by;  // what stopped the study before it finished ("" if it finished)
  double wall_seconds = 0;
};

struct EnsembleSettings {
  bool quiet = false;
  // Cycles between each replica's checkpoints (<store>/<id>.h5.checkpoint; 0: only on a stop
  // request). A resumed study continues every replica from its checkpoint.
  double checkpoint_every = 0;
  bool retry_failed = false;  // stored replicas with status failed run again
  double watchdog_seconds = 0;  // a replica with no sign of progress this long fails as hung; 0: never
  int threads = 1;  // threads within each replica (ranks x threads cores in use)
};

// Collective over comm; the report is meaningful on rank 0. On a stop request (SIGTERM,
// SIGUSR1, the wall time: lab/stop_request.hpp) no replica starts; running ones checkpoint and
// stop; the report says so (stopped_by) and the study is not finished.
EnsembleReport run_ensemble(const StudyPlan& plan, const ReplicaStore& store, MPI_Comm comm,
                            const EnsembleSettings& settings);

// A barrier that sleeps between tests (Open MPI's own barrier busy-polls a core): the other
// ranks wait this way while rank 0 assembles the study file.
void sleeping_barrier(MPI_Comm comm);

// The replicas each condition uses, in canonical order: [condition][k] -> task index.
std::vector<std::vector<long>> replicas_in_use(const StudyPlan& plan, const ReplicaStore& store);

}  // namespace liq::ensemble
