#pragma once
// What every slot of a contact model sees of one contact (or a lane pack of them) in one step,
// filled by the contact loop in slot order (as the LAMMPS GRANULAR model passes one state to
// each of its sub-models): the geometry and kinematics first, then what the normal law
// returns. A law reads the fields it needs; a field no compiled law reads costs nothing.
#include "dem/lanes.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

template <class T>
struct ContactState {
  Coeff<T> c;         // the pair's constants
  T overlap;          // d = r_i + r_j - |x_j - x_i| > 0, m
  T overlap_prev;     // d at the last step (0 for a new contact), m: loaded only when read
  V3<T> n;            // unit normal, from i to j
  T vn;               // normal relative velocity of j's contact point against i's, m/s
  V3<T> vt;           // its tangential part, m/s
  V3<T> dus;          // tangential displacement of the contact points this step, vt*dt, m
  T twist;            // rotation of the tangent plane about n this step, (w_i + w_j).n dt/2, rad
  V3<T> dtheta;       // rotation of j relative to i this step, (w_j - w_i)*dt, rad
  T fn_spring;        // normal spring force, N (after the normal slot)
  T kn_tangent;       // normal tangent stiffness dFn/dd, N/m (after the normal slot)
  T ks_tangent;       // tangential tangent stiffness dFs/dus, N/m
  // sqrt(tangent stiffness / the pair's kn or ks): scales a dashpot set from the pair constant
  // to the current stiffness (a constant critical damping ratio); exactly 1 for linear laws.
  T dash_n_scale, dash_s_scale;
  T contact_radius;   // sqrt(Rbar*d), m: computed only when a compiled law reads it
  double dt;          // s
  double phys_rate;   // physical seconds per simulated second (physical_clock.hpp; 0: quasi-static)
};

}  // namespace liq::dem
