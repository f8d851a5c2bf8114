#pragma once
// A DEM system: spheres, a contact model for pairs and one for walls, optional periodic cell,
// walls, body-force effects, the neighbour search, the integrator and the energy ledger.
// It knows nothing of triaxial tests: the lab drives it through wall velocities and cell
// strain rates, set between compute_forces() and advance() or before step().
//
// Particle indices may change at a list rebuild (spatial re-sorting for locality); the
// persistent identity of a particle is particles().id.
#include <memory>
#include <optional>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/effect.hpp"
#include "dem/energy_ledger.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/particles.hpp"
#include "dem/periodic_cell.hpp"
#include "dem/physical_clock.hpp"
#include "dem/state_archive.hpp"
#include "dem/thread_partition.hpp"
#include "dem/walls.hpp"

namespace liq::dem {

struct TimestepPolicy {
  double fixed = 0;     // s; 0 = automatic, safety * dt_crit
  double safety = 0.2;  // fraction of dt_crit in automatic mode, (0, 1]
};

class System {
 public:
  System(ContactModel particle_model, ContactModel wall_model);

  // ---- set-up (each validates and throws dem::Error)
  std::uint32_t add_particle(const Vec3& x, double radius, double density,
                             const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero());
  void set_periodic_cell(const Vec3& lengths);
  std::size_t add_wall(Wall wall);
  void add_effect(std::unique_ptr<Effect> effect);
  void set_skin(double skin);  // Verlet skin, m
  void set_timestep(TimestepPolicy policy);
  void set_local_damping(double alpha);  // [0, 1)
  void set_contact_models(ContactModel particle_model, ContactModel wall_model);
  void set_resort_interval(long steps);  // 0 = never re-sort
  // Threads for the pair loop and the integrator (1 = none); the results are the same bits for
  // any number (thread_partition.hpp).
  void set_threads(int threads);
  int threads() const { return threads_; }
  // The thread count new systems start with (liq run --threads): a process's resource, not
  // part of any replica's physics, so not in its config.
  static void set_default_threads(int threads);
  // Accumulate the contact virial at every force evaluation (for stress read-outs and
  // servos); without it the virial is accumulated only while a periodic cell deforms.
  void track_virial(bool on) { track_virial_ = on; }
  // Store each pair's total normal force (pairs().fn) at every force evaluation (measures);
  // wall contacts always keep theirs.
  void track_contact_forces(bool on) { track_contact_forces_ = on; }
  // Direct access; after changing positions or radii call invalidate().
  Particles& particles() { return particles_; }
  void set_radius(std::size_t i, double radius);  // keeps density; invalidates
  void invalidate() { dirty_ = true; }

  // ---- running
  void prepare();         // builds lists and the step if needed (also done by compute_forces)
  void compute_forces();  // forces at the current state
  void advance();         // one step with the forces just computed
  void step() {
    compute_forces();
    advance();
  }
  void run(long steps);
  // Saves or restores (by the archive's mode) everything a step carries to the next: particles
  // in their sorted order, both pair lists with their contact history, walls, cell, clocks,
  // step counters, the list's displacement accumulators and the ledger (system_state.cpp).
  // Between steps only (after advance()). A system restored was built with the same models,
  // effects, number of walls and periodic cell or none; it then steps as the saved one would.
  void checkpoint(StateArchive& a);

  // ---- reading
  const Particles& particles() const { return particles_; }
  PeriodicCell* cell() { return cell_ ? &*cell_ : nullptr; }
  const PeriodicCell* cell() const { return cell_ ? &*cell_ : nullptr; }
  std::vector<Wall>& walls() { return walls_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const PairList& pairs() const { return pairs_; }
  // Pairs within a pair effect's reach (lubrication), while the clock runs; else empty.
  const PairList& near_pairs() const { return near_pairs_; }
  const std::vector<WallContacts>& wall_contacts() const { return wall_contacts_; }
  const ContactModel& particle_model() const { return particle_model_; }
  const ContactModel& wall_model() const { return wall_model_; }
  const ForceSums& force_sums() const { return sums_; }  // of the last force evaluation
  // The ledger at the last step; the strain energy is evaluated from the contact state.
  EnergyLedger ledger() const;
  void reset_ledger();
  double strain_energy() const;  // J, stored in all contact springs now
  double time() const { return time_; }
  // The lab's physical clock (physical_clock.hpp): it advances by rate*dt each step; the lab
  // sets the rate (and may reset the time) between steps.
  const PhysicalClock& physical_clock() const { return clock_; }
  void set_physical_clock(const PhysicalClock& c);
  long steps() const { return steps_; }
  double dt() const { return dt_; }
  double critical_timestep() const { return dt_crit_; }
  double skin() const { return skin_; }
  double local_damping() const { return alpha_; }
  long rebuilds() const { return rebuilds_; }
  // Mean |net force| over particles at the last step, N. (After a step the particle force
  // records read zero: the integrator consumes them.)
  double mean_unbalanced_force() const { return mean_unbalanced_force_; }

 private:
  bool needs_rebuild() const;
  void rebuild();

  ContactModel particle_model_, wall_model_;
  Particles particles_;
  std::optional<PeriodicCell> cell_;
  std::vector<Wall> walls_;
  std::vector<std::unique_ptr<Effect>> effects_;
  NeighborSearch search_;
  PairList pairs_;
  NeighborSearch near_search_;  // pairs within an effect's reach (lubrication), when one has it
  PairList near_pairs_;
  bool has_near_pairs_ = false;
  std::vector<WallContacts> wall_contacts_;

  TimestepPolicy policy_;
  double skin_ = 0;  // 0 = automatic: 0.1 * smallest diameter at the first build
  double alpha_ = 0;
  long resort_interval_ = 1000;
  bool track_virial_ = false;
  bool track_contact_forces_ = false;
  static inline int default_threads_ = 1;
  int threads_ = default_threads_;
  ThreadPartition partition_;
  bool partition_stale_ = true;  // the pair list changed since the partition was built

  // state
  double time_ = 0, dt_ = 0, dt_crit_ = 0;
  PhysicalClock clock_;
  long steps_ = 0, rebuilds_ = 0, last_resort_ = -1;
  bool dirty_ = true, forces_ready_ = false, forces_consumed_ = false;
  double mean_unbalanced_force_ = 0;
  std::vector<Rec4> disp_;  // displacement since the last build
  double max_disp2_ = 0;
  Vec3 L_build_ = Vec3::Ones();
  std::vector<double> wall_build_;  // wall offset (plane) or radius (cylinder) at the build

  // per-step buffers
  std::vector<Rec4> td_;  // dashpot torques (with a shear dashpot)
  std::vector<std::vector<Vec3>> effect_f_, effect_t_;
  std::vector<Rec4> vbar_, wbar_;
  ForceSums sums_;
  EnergyLedger ledger_;
};

}  // namespace liq::dem
