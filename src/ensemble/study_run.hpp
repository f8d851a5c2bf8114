#pragma once
// A study run end to end, as one call: the store checked, the replicas scheduled (every rank),
// the results gathered and summarised, the study file written (rank 0). `liq ensemble` is this
// call and its messages; `liq calibrate` and `liq loop` run their ensembles through it too.
#include <mpi.h>

#include <string>

#include "ensemble/plan.hpp"
#include "ensemble/scheduler.hpp"
#include "ensemble/summary.hpp"

namespace liq::ensemble {

struct StudyRunOptions {
  std::string output = "study.h5";  // study file; replicas in <output>.replicas/
  std::string store;                // "" = <output>.replicas/; a calibration's trials share one
  bool resume = false;              // keep the store's finished replicas (else refuse to touch them)
  EnsembleSettings settings;
};

struct StudyRun {
  enum class Ended {
    finished,     // the study file is written (rank 0)
    refused,      // the store holds finished replicas and `resume` was not given
    stopped,      // a stop request (signal, wall time) ended it before the end: no study file
    not_written,  // the replicas ran, the study file could not be written (message says why)
  };
  Ended ended = Ended::finished;
  EnsembleReport report;  // meaningful on rank 0
  StudySummary summary;   // rank 0, when finished
  std::vector<std::vector<lab::ReplicaResult>> results;  // rank 0, when finished: per condition, in use
  std::string store_dir;
  long held = 0;        // refused: the finished replicas the store holds
  std::string message;  // not_written: the reason
};

// Collective over comm: every rank returns the same `ended`.
StudyRun run_study(const StudyPlan& plan, const StudyRunOptions& options, MPI_Comm comm);

}  // namespace liq::ensemble
