#pragma once
// The stress of each particle (compression positive), the particle-scale form of the Love-Weber
// average (Christoffersen et al. 1981): sigma_i = (1/V_i) sum_c F_c (x) r_ic over its contacts,
// with F_c the spring force particle i exerts on its partner (normal and shear) and r_ic the
// vector from i's centre to the contact point (radius minus half the overlap, along the normal;
// to a wall, the contact's own branch vector). V_i = v_i V / sum_k v_k, the particle's share of
// the specimen's volume V in proportion to its own, so sum_i V_i sigma_i = sum_c F_c (x) l_c:
// the volume-weighted mean of the particle stresses is the specimen's stress. Not symmetric in
// general (a particle out of moment equilibrium); component (a, b) is F_a r_b as in
// dem/stress.hpp.
#include <vector>

#include "dem/system.hpp"
#include "measure/contacts.hpp"

namespace liq::measure {

// One tensor per particle; `contacts` from current_contacts(s, true) (walls included), volume
// the specimen's (m^3).
std::vector<dem::Mat3> particle_stresses(const dem::System& s, const std::vector<Contact>& contacts, double volume);

}  // namespace liq::measure
