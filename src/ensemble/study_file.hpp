#pragma once
// The HDF5 study file (layout in README.md, "Study file"), assembled from the replica store
// once every replica is in it, written to a temporary name, fsync'd and renamed:
//   /study                 the study YAML as given; attributes name, seed, base, liq_version
//   /run                   attributes of the invocation that assembled it (ranks, counts, wall time)
//   /conditions/<column>   the condition table: descriptors and each factor's value
//   /replica_table/<col>   one row per replica in use: condition, packing, id, seed, outcome
//   /replicas/<id>/...     every replica's file (result, stages, series, extrema), copied whole
//   /summary/conditions    per-condition statistics, /summary/life/<field> (conditions x 5),
//   /summary/curves, /summary/effects
#include <string>
#include <vector>

#include "ensemble/plan.hpp"
#include "ensemble/replica_store.hpp"
#include "ensemble/scheduler.hpp"
#include "ensemble/summary.hpp"

namespace liq::ensemble {

// results[c][k]: the replica of task in_use[c][k], as loaded for the summary.
void write_study_file(const std::string& path, const StudyPlan& plan, const ReplicaStore& store,
                      const std::vector<std::vector<long>>& in_use,
                      const std::vector<std::vector<lab::ReplicaResult>>& results, const StudySummary& summary,
                      const EnsembleReport& report, int ranks);

}  // namespace liq::ensemble
