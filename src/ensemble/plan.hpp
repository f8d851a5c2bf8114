#pragma once
// A study expanded into conditions and replicas, in canonical order (condition-major, then
// packing index). Every rank builds the same plan from the study file, so a replica is named
// by its index alone; every replica's config is resolved here, so a bad factor is reported
// before anything runs.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/replica_spec.hpp"
#include "io/study_spec.hpp"

namespace liq::ensemble {

struct Condition {
  long index = 0;
  std::vector<std::pair<std::string, std::string>> values;  // factor or parameter key -> value
  std::vector<std::string> overrides;                       // `key=value`, common ones first
  // Descriptors of the resolved config (the curve groups and the condition table).
  std::string test, waveform;
  double csr = 0;           // sigma_d / (2 sigma'_3c)
  double static_ratio = 0;  // q_s / sigma'_3c
  double Dr = 0, frequency = 0, sigma3 = 0, amplitude = 0;
  long cycle_limit = 0;
};

struct ReplicaTask {
  long index = 0;  // in StudyPlan::tasks
  long condition = 0, packing = 0;
  std::string id;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  // the condition's, then specimen.seed
  double expected_cost = 1;            // relative: particles x expected cycles
  io::ReplicaSpec spec;                // resolved once, here (its replica process resolves it again)
};

struct StudyPlan {
  io::StudySpec study;
  std::vector<Condition> conditions;
  std::vector<ReplicaTask> tasks;  // per_condition per condition, condition-major
  long per_condition = 0;          // planned: packings, or precision.max_replicas
  long first_stage = 0;            // replicas per condition that always run (pilots or all)
  const ReplicaTask& task(long condition, long packing) const {
    return tasks[condition * per_condition + packing];
  }
};

// Throws io::ConfigError naming the study file, line and key.
StudyPlan make_plan(const io::StudySpec& study);

}  // namespace liq::ensemble
