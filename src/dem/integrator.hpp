#pragma once
// Central-difference integration with local (Cundall) damping, as PFC (DESIGN.md section 3):
//   F_local = -alpha*|F|*sign(v) on every translational and rotational degree of freedom,
//   v(t + dt/2) = v(t - dt/2) + (F + F_local)/m * dt,   x(t + dt) = ratio*x(t) + v(t + dt/2)*dt,
// ratio being the affine scaling of a periodic cell (1 without one). The whole-step velocity
// vbar = (v(t - dt/2) + v(t + dt/2))/2 satisfies exactly
//   KE(t + dt/2) - KE(t - dt/2) = dt * sum_i F_i . vbar_i,
// so every force's work is booked against vbar: this keeps the ledger's dissipation terms
// consistent with the motion they caused.
#include <vector>

#include "dem/particles.hpp"

namespace liq::dem {

struct IntegratorSums {
  double kinetic = 0;         // J, with whole-step velocities
  double local_absorbed = 0;  // J, this step
  double dashpot_power = 0;   // W, sum fd.vbar + td.wbar (dashpot forces on particles)
  double max_disp2 = 0;       // m^2, largest squared displacement since the last list build
  double mean_unbalanced_force = 0;  // N, mean |net force| over particles
};

struct IntegratorInput {
  double dt = 0;
  double alpha = 0;           // local damping coefficient
  Vec3 ratio = Vec3::Ones();  // affine position scaling of this step
  bool dashpots = false;  // book the dashpot forces of the particle states (then zero them)
  Rec4* td = nullptr;     // dashpot torques (null without a shear dashpot); zeroed once read
  Rec4* vbar = nullptr;  // out: whole-step velocities, when effects need them (else null)
  Rec4* wbar = nullptr;
  int threads = 1;  // the sums are taken per chunk (chunk_size) in any case: the same bits
};

// Consumes the forces: force, torque and dashpot records are zero afterwards, which saves the
// next force evaluation a pass over them (it matters once the particles outgrow the cache).
void integrate(Particles& p, const IntegratorInput& in, std::vector<Rec4>& disp,
               IntegratorSums& out);

}  // namespace liq::dem
