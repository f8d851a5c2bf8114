#include "ensemble/study_run.hpp"

#include "ensemble/replica_store.hpp"
#include "ensemble/study_file.hpp"

namespace liq::ensemble {

StudyRun run_study(const StudyPlan& plan, const StudyRunOptions& o, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  StudyRun out;
  out.store_dir = o.store.empty() ? store_dir_for(o.output) : o.store;
  long refuse = 0;
  if (rank == 0) {
    out.held = long(ReplicaStore(out.store_dir).finished().size());
    refuse = out.held > 0 && !o.resume;
  }
  MPI_Bcast(&refuse, 1, MPI_LONG, 0, comm);
  if (refuse) {
    out.ended = StudyRun::Ended::refused;
    return out;
  }
  const ReplicaStore store(out.store_dir);
  out.report = run_ensemble(plan, store, comm, o.settings);
  long stopped = out.report.stopped_by.empty() ? 0 : 1;
  MPI_Bcast(&stopped, 1, MPI_LONG, 0, comm);
  if (stopped) {
    out.ended = StudyRun::Ended::stopped;
    return out;
  }
  long written = 1;
  if (rank == 0) {
    try {
      const auto in_use = replicas_in_use(plan, store);
      std::vector<std::vector<lab::ReplicaResult>> results(in_use.size());
      std::vector<std::vector<std::string>> ids(in_use.size());
      for (std::size_t c = 0; c < in_use.size(); ++c)
        for (long t : in_use[c]) {
          const std::string& id = plan.tasks[t].id;
          lab::ReplicaResult r;
          if (store.has(id)) {
            r = store.get(id);
          } else {
            r.status = "failed";
            r.reason = "result could not be stored";
          }
          results[c].push_back(std::move(r));
          ids[c].push_back(id);
        }
      out.summary = summarize(plan, results, ids);
      write_study_file(o.output, plan, store, in_use, results, out.summary, out.report, size);
      out.results = std::move(results);
    } catch (const std::exception& e) {
      out.message = e.what();
      written = 0;
    }
  }
  sleeping_barrier(comm);  // the other ranks sleep while rank 0 writes (a broadcast would spin)
  MPI_Bcast(&written, 1, MPI_LONG, 0, comm);
  out.ended = written ? StudyRun::Ended::finished : StudyRun::Ended::not_written;
  return out;
}

}  // namespace liq::ensemble
