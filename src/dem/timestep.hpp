#pragma once
// Stable central-difference step (DESIGN.md section 3): per particle, translation and rotation,
//   dt_crit = min_i( sqrt(m_i / sum_c(kn + ks)),  sqrt(I_i / sum_c(ks r_i^2 + kr)) ),
// summed over the particle's current contacts (pairs and walls), kn the normal law's tangent
// stiffness at the contact's overlap plus `margin` (the skin: no overlap grows more than that
// before the next list build, when the step is recomputed). A particle without contacts
// counts one contact of the stiffest kind it may meet (a like particle or a wall), so a free
// particle about to collide is covered.
#include <array>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace liq::dem {

double stable_timestep(const Particles& p, const PairList& pairs,
                       const std::vector<WallContacts>& wall_contacts,
                       const std::vector<Wall>& walls, const Vec3& L,
                       const ContactModel& particle_model, const ContactModel& wall_model,
                       double margin);

}  // namespace liq::dem
