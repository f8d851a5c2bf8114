#pragma once
// Physical effects on particles (gravity, pore-fluid drag, lubrication between near neighbours):
// an item in a list the engine applies after the contacts, each step. An effect adds forces and torques into its own
// buffers; the engine adds them to the particles and books their work in the effect's own
// ledger channel, so the integrator never changes for a new effect. An effect owns its
// parameters, their defaults (off) and validation; it registers itself from its own file.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dem/models/law_params.hpp"
#include "dem/particles.hpp"
#include "dem/periodic_cell.hpp"
#include "dem/physical_clock.hpp"
#include "dem/state_archive.hpp"

namespace liq::dem {

class ContactList;

struct EffectContext {
  double time = 0;                     // s, simulated, of this force evaluation
  PhysicalClock clock;                 // the lab's physical time and rate
  double dt = 0;                       // s
  const PeriodicCell* cell = nullptr;  // null without a periodic cell
  const ContactList* pairs = nullptr;  // the Verlet pairs, holding every pair within pair_reach
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;
  // The gap, m, up to which this effect acts between two spheres: the neighbour list then holds
  // every pair closer than it (on top of the skin). 0: the effect acts on single particles.
  virtual double pair_reach(const Particles&) const { return 0; }
  // The power, W, of the last add_forces' pair forces through the cell's affine deformation
  // (sum of f n . (rate o l)): a pair force that sees the affine approach dissipates it too; the
  // ledger books it in the effect's channel and, as work of the deformation, in the boundary's.
  virtual double affine_power() const { return 0; }
  // Adds this effect's force and torque on every particle (buffers are zeroed and sized).
  virtual void add_forces(const Particles& p, const EffectContext& ctx, std::vector<Vec3>& force,
                          std::vector<Vec3>& torque) = 0;
  // Saves or restores whatever the effect carries from one step to the next (a checkpoint;
  // state_archive.hpp). The effects so far keep none: their buffers are refilled every step.
  virtual void checkpoint(StateArchive&) {}
};

struct EffectEntry {
  std::string name;
  std::vector<ParamInfo> params;
  std::function<std::unique_ptr<Effect>(const LawParams&)> make;
  bool reads_clock = false;  // it reads the physical clock
};
const std::vector<EffectEntry>& registered_effects();
const EffectEntry* find_effect(const std::string& name);
bool add_effect(EffectEntry entry);
// Validates against the declaration (unknown key, range) and builds the effect.
std::unique_ptr<Effect> make_effect(const std::string& name, const LawParams& params);

}  // namespace liq::dem
