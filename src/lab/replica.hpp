#pragma once
// One replica: one virtual cyclic (or monotonic) triaxial test on one random packing, the way
// the seed paper's lab and PFC model do it (paper 2.2-3.5, 4.1-4.6; DESIGN.md section 4):
//   generate -> isotropic consolidation -> static deviator -> cyclic (or monotonic) loading at
//   constant volume -> stop at liquefaction or the cycle limit.
// The ensemble runs every replica through run_replica(); the lab knows nothing of MPI.
#include <string>
#include <vector>

#include "io/replica_spec.hpp"
#include "lab/records.hpp"
#include "lab/servo.hpp"

namespace liq::lab {

struct StageCheck {
  std::string stage;
  long steps = 0;
  Equilibrium equilibrium;
};

// Where a replica's time goes: one entry per stage, in order (stage_cost.hpp).
struct StageCost {
  std::string stage;
  long steps = 0;           // DEM steps (preparation: of every attempt)
  double wall_seconds = 0;  // the loading stage's: the replica's time not in earlier stages
  long attempts = 1;        // preparations made (preparation only; 0: restored from the cache)
  long first_step = 0;      // the system's step count when the stage began (the loading stage's steps)
  std::string source;       // where a result not computed now came from: "cached", "given" (by the config)
};

struct ReplicaResult {
  // "ok", "failed" (never a fake result) or "interrupted" (stopped on request, after its
  // checkpoint if it had reached one: not a result, never stored)
  std::string status = "ok";
  std::string reason;         // why it failed
  std::string stage;          // the stage running when it ended (the last one when ok)
  // Outcome (cyclic): cycles to liquefaction by the primary criterion; the cycle limit when
  // censored (then "N_L > limit").
  bool liquefied = false, censored = false;
  // Liquefied before the load first reversed: the specimen flowed on first loading (its static
  // undrained strength is below the load), which is not a cyclic count; summaries keep such
  // replicas out of the N_L estimate and count them apart.
  bool flow_first_load = false;
  double N_L = 0;
  std::string primary;
  double N_ru = -1, N_double_amplitude = -1, N_single_amplitude = -1, N_peak_strain = -1;
  double ru_peak = 0, eps_peak = 0, cycles_run = 0;
  // Specimen.
  long particles = 0;
  double d50 = 0;  // m
  double e_min_dem = 0, e_max_dem = 0, e_min_lab = 0, e_max_lab = 0;
  double Dr_target = 0, Dr_reached = 0, e_reached = 0, mu_prep = 0;
  double Dr_tolerance = 0;  // the preparation's: |Dr_reached - Dr_target| it aims within
  std::string packing_digest;  // of the prepared packing, before consolidation
  double sigma3c = 0;    // Pa, lateral effective stress at the start of loading (ru's base)
  double du_static = 0;  // Pa, pore pressure of an undrained static deviator
  std::vector<StageCheck> stages;
  std::vector<StageCost> cost;
  // Time scaling (DESIGN.md section 4).
  double modulus = 0;           // Pa, undrained axial modulus from the step test
  double T1 = 0, T_sim = 0;     // s, specimen's axial period; simulated loading period
  double steps_per_cycle = 0, dt = 0, dt_crit = 0;
  double inertial_bound = 0, inertial_max = 0, clock_min = 1;
  double wall_seconds = 0, seconds_per_cycle = 0;
  // Fidelity.
  double q_error_max = 0;   // max |q - q_target| at the peaks and troughs / sigma_d
  double eps_v_max = 0;     // max |volumetric strain| during undrained loading
  double ledger_error = 0;  // |balance error| / sum |boundary-work increments|, since preparation
  // The pore fluid under the drainage law (drainage.hpp), J: the work the specimen's volume
  // change did on it, and what it stores and what drainage dissipated (their sum is the work).
  double fluid_work = 0, fluid_stored = 0, fluid_drained = 0;
  double porosity0 = 0;  // at the start of loading: the drainage law's n
  // Monotonic CU test.
  double peak_q = 0, initial_modulus = 0;  // Pa
  std::vector<StateRecord> series;   // at the output interval
  std::vector<StateRecord> extrema;  // at every peak and trough
};

// Receives what a long run has to say: information lines before loading and a progress tick
// (remaining_s < 0: no estimate yet, the stage has not progressed enough to give a rate).
class Progress {
 public:
  virtual ~Progress() = default;
  virtual void info(const std::string&) {}
  virtual void tick(const std::string& stage, double cycle, double ru, double eps_a,
                    double elapsed_s, double remaining_s) {
    (void)stage, (void)cycle, (void)ru, (void)eps_a, (void)elapsed_s, (void)remaining_s;
  }
};

// Where a replica keeps its checkpoints (checkpoint.hpp); by default it keeps none.
struct CheckpointSettings {
  std::string path;    // "" = no checkpoints
  double every = 0;    // cycles between checkpoints; 0 = only when a stop is requested
  bool resume = true;  // continue from `path` if it holds this replica's checkpoint
};

ReplicaResult run_replica(const io::ReplicaSpec& spec, Progress& progress,
                          const CheckpointSettings& checkpoints = {});

}  // namespace liq::lab
