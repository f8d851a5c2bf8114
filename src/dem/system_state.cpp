// A system's state between steps, saved or restored for a checkpoint (System::checkpoint).
// Everything listed is carried from one step to the next; what a step recomputes before reading
// it (forces, force sums, the effects' per-step buffers) is left out, with the buffers' sizes
// restored as a rebuild would set them.
#include <stdexcept>

#include "dem/system.hpp"

namespace liq::dem {
namespace {

void checkpoint_list(StateArchive& a, const std::string& name, ContactList& c) {
  const StateArchive::Scope scope(a, name);
  a.value("count", c.count);
  a.value("stride", c.stride);
  a.values("blocks", c.blocks);
  a.values("extra", c.extra);
  a.values("history", c.history);
  a.values("fn", c.fn);
}

void checkpoint_wall(StateArchive& a, Wall& w) {
  const StateArchive::Scope scope(a, w.name);
  if (auto* p = std::get_if<PlaneWall>(&w.shape)) {
    a.value("point", p->point);
    a.value("normal", p->normal);
    a.value("velocity", p->velocity);
    a.value("velocity_prev", p->velocity_prev);
  } else {
    auto& c = std::get<CylinderWall>(w.shape);
    a.value("centre", c.centre);
    a.value("radius", c.radius);
    a.value("radial_velocity", c.radial_velocity);
    a.value("radial_velocity_prev", c.radial_velocity_prev);
  }
  a.value("force", w.force);
  a.value("radial_force", w.radial_force);
  a.value("contacts", w.contacts);
  a.value("dashpot_force", w.dashpot_force);
  a.value("dashpot_radial_force", w.dashpot_radial_force);
}

}  // namespace

void System::checkpoint(StateArchive& a) {
  if (a.saving() && (forces_ready_ || !forces_consumed_ || dirty_))
    throw std::logic_error("System::checkpoint: only between steps");
  const StateArchive::Scope scope(a, "system");
  {
    const StateArchive::Scope p(a, "particles");
    a.values("s", particles_.s);
    a.values("m", particles_.m);
    a.values("inv_m", particles_.inv_m);
    a.values("inv_I", particles_.inv_I);
    a.values("id", particles_.id);
  }
  bool periodic = cell_.has_value();
  a.value("periodic", periodic);
  if (periodic != cell_.has_value())
    throw std::runtime_error("checkpoint: saved " + std::string(periodic ? "with" : "without") +
                             " a periodic cell, restored into a system " + (periodic ? "without" : "with") + " one");
  if (cell_) {
    a.value("cell/L", cell_->L);
    a.value("cell/rate", cell_->rate);
    a.value("cell/rate_prev", cell_->rate_prev);
  }
  long walls = long(walls_.size());
  a.value("walls", walls);
  if (walls != long(walls_.size()))
    throw std::runtime_error("checkpoint: saved with " + std::to_string(walls) + " walls, restored into " +
                             std::to_string(walls_.size()));
  for (auto& w : walls_) checkpoint_wall(a, w);

  checkpoint_list(a, "pairs", pairs_);
  partition_stale_ = true;  // restored lists need their own partition
  a.value("has_near_pairs", has_near_pairs_);
  checkpoint_list(a, "near_pairs", near_pairs_);
  long lists = long(wall_contacts_.size());
  a.value("wall_lists", lists);
  wall_contacts_.resize(std::size_t(lists));
  for (std::size_t w = 0; w < wall_contacts_.size(); ++w)
    checkpoint_list(a, "wall_contacts/" + std::to_string(w), wall_contacts_[w]);
  double cutoff = search_.cutoff(), near_cutoff = near_search_.cutoff();
  a.value("cutoff", cutoff);
  a.value("near_cutoff", near_cutoff);
  search_.set_cutoff(cutoff);
  near_search_.set_cutoff(near_cutoff);

  a.value("policy", policy_);
  a.value("skin", skin_);
  a.value("alpha", alpha_);
  a.value("resort_interval", resort_interval_);
  a.value("track_virial", track_virial_);
  a.value("track_contact_forces", track_contact_forces_);
  a.value("time", time_);
  a.value("dt", dt_);
  a.value("dt_crit", dt_crit_);
  a.value("clock", clock_);
  a.value("steps", steps_);
  a.value("rebuilds", rebuilds_);
  a.value("last_resort", last_resort_);
  a.value("mean_unbalanced_force", mean_unbalanced_force_);
  a.values("disp", disp_);
  a.value("max_disp2", max_disp2_);
  a.value("L_build", L_build_);
  a.values("wall_build", wall_build_);
  a.values("dashpot_torques", td_);  // zero between steps; its size says whether there is a shear dashpot

  {
    const StateArchive::Scope l(a, "ledger");
    a.value("kinetic", ledger_.kinetic);
    a.value("strain", ledger_.strain);
    a.value("slip", ledger_.slip);
    a.value("rolling_slip", ledger_.rolling_slip);
    a.value("damping_dashpot", ledger_.damping_dashpot);
    a.value("damping_local", ledger_.damping_local);
    a.value("boundary_work", ledger_.boundary_work);
    a.value("boundary_work_abs", ledger_.boundary_work_abs);
    a.value("kinetic0", ledger_.kinetic0);
    a.value("strain0", ledger_.strain0);
    for (auto& [name, work] : ledger_.effect_work) a.value("effect/" + name, work);
  }
  for (auto& e : effects_) {
    const StateArchive::Scope s(a, "effect/" + e->name());
    e->checkpoint(a);
  }
  if (!a.saving()) {
    const std::size_t n = particles_.size();
    effect_f_.assign(effects_.size(), std::vector<Vec3>(n));
    effect_t_.assign(effects_.size(), std::vector<Vec3>(n));
    vbar_.assign(effects_.empty() ? 0 : n, Rec4{});
    wbar_.assign(effects_.empty() ? 0 : n, Rec4{});
    sums_ = ForceSums{};
    dirty_ = false;
    forces_ready_ = false;
    forces_consumed_ = true;
  }
}

}  // namespace liq::dem
