#pragma once
// The stages of a triaxial test, run in order by run_replica() on one specimen. Each stage
// ramps its target from where the last one left off and ends with an equilibrium check.
#include <vector>

#include "io/replica_spec.hpp"
#include "lab/drainage.hpp"
#include "lab/replica.hpp"
#include "lab/servo.hpp"
#include "lab/triaxial_cell.hpp"
#include "measure/porosity.hpp"

namespace liq::lab {

struct Specimen;

// The DEM material's density limits (cached) and a specimen prepared at the target Dr against
// them; fills the specimen fields of the result (preparation.cpp).
Specimen prepare_specimen(const io::ReplicaSpec& spec, Progress& progress, ReplicaResult& res);

struct LabContext {
  const io::ReplicaSpec& spec;
  TriaxialCell& cell;
  Servo& servo;
  double d50;  // m
  Progress& progress;
  ReplicaResult& result;
  std::vector<measure::MeasurementSphere> spheres() const;  // as the specimen is now
};

// Isotropic consolidation to sigma'_3c with the material's friction (consolidation.cpp).
void consolidate(LabContext& c);

// Static deviator q_s: drained (anisotropic consolidation, then the valves close) or undrained
// (the paper's PFC samples); sets result.sigma3c and result.du_static (static_shear.cpp).
void apply_static_shear(LabContext& c);

// The specimen's undrained axial modulus by a small strain step, its axial period T_1 and the
// loading period T_sim = max(T_I, periods_T1 * T_1) (time_scaling.cpp).
struct TimeScale {
  double modulus = 0;  // Pa
  double T1 = 0;       // s
  double T_I = 0;      // s, period that keeps the inertial number at its bound
  double T_sim = 0;    // s
  double seconds_per_step = 0;  // wall time measured during the step test
};
TimeScale measure_time_scale(LabContext& c, double strain_amplitude_per_pa);

// The inertial number I = eps_dot d50 sqrt(rho / max(p', 0.05 sigma'_3c)) (DESIGN.md 4).
double inertial_number(const LabContext& c, double strain_rate, double p);

// The drainage law during loading (drainage.hpp) with its fluid bookkeeping: the volume to
// hold each step, and at the end the fluid's work, stored and drained energy into the result.
class FluidBoundary {
 public:
  // dt_phys: the largest physical duration of a step in this stage (s). Resumed from a
  // checkpoint, the law's state comes from it and its stability was checked at the start.
  FluidBoundary(LabContext& c, double volume0, double dt_phys, bool resumed = false);
  ~FluidBoundary();
  // The volume to hold over the coming step, from the pore pressure now (Pa); the step's
  // physical duration comes from the engine's physical clock.
  double volume_for(double u);
  void finish();
  void checkpoint(dem::StateArchive& a);

 private:
  LabContext& c_;
  std::unique_ptr<DrainageLaw> law_;
  double u_prev_ = 0, v_prev_ = 0;
  bool first_ = true;
};

// Cyclic undrained loading at constant volume until the primary liquefaction criterion or the
// cycle limit (cyclic_loading.cpp).
// With checkpoints (checkpoint.hpp) it saves its state when they are due, and stops with
// Interrupted after one written on a stop request; `resumed` continues a saved state.
class Checkpoints;
void run_cyclic(LabContext& c, const TimeScale& ts, Checkpoints& checkpoints, dem::StateArchive* resumed);

// Monotonic undrained (CU) compression to the target axial strain (monotonic_loading.cpp).
void run_monotonic(LabContext& c, const TimeScale& ts);

}  // namespace liq::lab
