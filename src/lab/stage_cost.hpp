#pragma once
// A replica's cost breakdown (ReplicaResult::cost): DEM steps and wall seconds of each stage
// (density limits, preparation, consolidation, static shear, time scaling, loading), written to
// the replica file's /cost and printed by liq run, so a user sees where a replica's time goes.
#include <chrono>
#include <string>

#include "dem/system.hpp"
#include "lab/replica.hpp"

namespace liq::lab {

using CostClock = std::chrono::steady_clock;

inline double seconds_since(CostClock::time_point t0) {
  return std::chrono::duration<double>(CostClock::now() - t0).count();
}

// Runs f() as one stage of sys: its steps from the system's counter, its wall time measured.
template <class F>
void timed_stage(ReplicaResult& r, const std::string& stage, const dem::System& sys, F&& f) {
  const long s0 = sys.steps();
  const auto t0 = CostClock::now();
  f();
  r.cost.push_back({stage, sys.steps() - s0, seconds_since(t0), 1, s0, {}});
}

// The loading stage outlives a checkpoint: opened when loading starts (its first step kept),
// its steps set when it ends and its wall time, once the replica's is known, as the replica's
// time not in an earlier stage (so a resumed replica's count both runs).
void open_loading_cost(ReplicaResult& r, const std::string& stage, long first_step);
void close_loading_cost(ReplicaResult& r, long last_step);
void settle_loading_wall(ReplicaResult& r);

// "cost: density limits 0 steps (cached), preparation 524400 steps 61.2 s (2 attempts), ..."
std::string cost_line(const ReplicaResult& r);

}  // namespace liq::lab
