#include "lab/records.hpp"

#include "lab/servo.hpp"
#include "measure/coordination.hpp"
#include "measure/fabric.hpp"
#include "measure/force_anisotropy.hpp"
#include "measure/force_chains.hpp"

namespace liq::lab {

const std::vector<Field>& state_fields() {
  using R = StateRecord;
  static const std::vector<Field> f = {
      {"event", "0 interval, 1 peak, 2 trough, 3 end of loading", &R::event},
      {"time", "s", &R::time},
      {"sim_time", "s", &R::sim_time},
      {"cycle", "cycles", &R::cycle},
      {"eps_a", "1", &R::eps_a},
      {"eps_v", "1", &R::eps_v},
      {"q_target", "Pa", &R::q_target},
      {"q", "Pa", &R::q},
      {"p", "Pa", &R::p},
      {"sigma1", "Pa", &R::sigma1},
      {"sigma3", "Pa", &R::sigma3},
      {"du", "Pa", &R::du},
      {"ru", "1", &R::ru},
      {"Z", "1", &R::Z},
      {"Zm", "1", &R::Zm},
      {"porosity", "1", &R::porosity},
      {"porosity_spheres", "1", &R::porosity_spheres},
      {"strong_chains", "contacts", &R::strong},
      {"weak_chains", "contacts", &R::weak},
      {"fabric_l1", "1", &R::fabric_l1},
      {"fabric_l2", "1", &R::fabric_l2},
      {"fabric_l3", "1", &R::fabric_l3},
      {"fabric_anisotropy", "1", &R::fabric_anisotropy},
      {"fabric_ac", "1", &R::fabric_ac},
      {"force_fabric_l1", "1", &R::force_l1},
      {"force_fabric_l2", "1", &R::force_l2},
      {"force_fabric_l3", "1", &R::force_l3},
      {"force_fabric_anisotropy", "1", &R::force_anisotropy},
      {"force_fabric_ac", "1", &R::force_ac},
      {"normal_force_an", "1", &R::force_an},
      {"energy_strain", "J", &R::e_strain},
      {"energy_kinetic", "J", &R::e_kinetic},
      {"energy_slip", "J", &R::e_slip},
      {"energy_rolling_slip", "J", &R::e_rolling_slip},
      {"energy_damping_dashpot", "J", &R::e_damping_dashpot},
      {"energy_damping_local", "J", &R::e_damping_local},
      {"energy_boundary", "J", &R::e_boundary},
      {"unbalanced_ratio", "1", &R::unbalanced},
      {"inertial_number", "1", &R::inertial},
  };
  return f;
}

void measure_state(const TriaxialCell& cell, const std::vector<measure::MeasurementSphere>& spheres,
                   StateRecord& r) {
  const auto& s = cell.system();
  const auto contacts = measure::current_contacts(s);
  const auto z = measure::coordination(contacts, s.particles().size());
  r.Z = z.Z;
  r.Zm = z.Zm;
  const auto chains = measure::force_chains(contacts);
  r.strong = double(chains.strong);
  r.weak = double(chains.weak);
  const auto f = measure::fabric(contacts);
  r.fabric_l1 = f.normals.eigenvalues[0];
  r.fabric_l2 = f.normals.eigenvalues[1];
  r.fabric_l3 = f.normals.eigenvalues[2];
  r.fabric_anisotropy = f.normals.anisotropy;
  r.fabric_ac = f.normals.a_c;
  r.force_l1 = f.forces.eigenvalues[0];
  r.force_l2 = f.forces.eigenvalues[1];
  r.force_l3 = f.forces.eigenvalues[2];
  r.force_anisotropy = f.forces.anisotropy;
  r.force_ac = f.forces.a_c;
  r.force_an = measure::normal_force_anisotropy(contacts, f.normals.phi).a_n;
  r.porosity = 1.0 - measure::solid_volume(s, contacts) / cell.volume();
  double ns = 0;
  for (const auto& m : spheres) ns += measure::sphere_porosity(s, contacts, m);
  r.porosity_spheres = spheres.empty() ? 0 : ns / double(spheres.size());
  const auto l = s.ledger();
  r.e_strain = l.strain;
  r.e_kinetic = l.kinetic;
  r.e_slip = l.slip;
  r.e_rolling_slip = l.rolling_slip;
  r.e_damping_dashpot = l.damping_dashpot;
  r.e_damping_local = l.damping_local;
  r.e_boundary = l.boundary_work;
  r.unbalanced = unbalanced_ratio(s);
}

}  // namespace liq::lab
