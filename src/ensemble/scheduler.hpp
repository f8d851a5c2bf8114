#pragma once
// MPI scheduling of a study's replicas (DESIGN.md section 5). Every rank computes: rank 0's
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
  double wall_seconds = 0;
};

// Collective over comm; the report is meaningful on rank 0.
EnsembleReport run_ensemble(const StudyPlan& plan, const ReplicaStore& store, MPI_Comm comm, bool quiet);

// A barrier that sleeps between tests (Open MPI's own barrier busy-polls a core): the other
// ranks wait this way while rank 0 assembles the study file.
void sleeping_barrier(MPI_Comm comm);

// The replicas each condition uses, in canonical order: [condition][k] -> task index.
std::vector<std::vector<long>> replicas_in_use(const StudyPlan& plan, const ReplicaStore& store);

}  // namespace liq::ensemble
