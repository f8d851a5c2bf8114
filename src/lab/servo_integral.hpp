#pragma once
// Integral action for the axial servo of the cyclic stage (DESIGN.md section 4, "Servo").
// The proportional servo (servo.hpp) sets the wall's strain rate from the stress error, its gain
// from the stiffness K of the wall contacts alone: r_p = alpha (sigma_target - sigma) / (K dt).
// A specimen that strains steadily while its target holds or moves slowly (creep as the pore
// pressure builds, a softening skeleton) needs a steady wall speed, and the proportional servo
// gives one only for a steady error: in a paper-scale cylinder, 300-500 Pa (5% of sigma_d) at
// every peak and trough. The integral of the proportional rate supplies that speed instead:
//   r = r_p + r_i,   dr_i/dt = r_p / T_i,
// so a steady error cannot persist, and a sine is followed with an error of order
// (omega tau)^2 instead of omega tau. tau = K dt / (alpha K_t) is the proportional loop's time
// constant for the specimen's tangent stiffness K_t = dq/deps_a, and the damping ratio is
// zeta = sqrt(T_i / tau) / 2. K_t falls by orders of magnitude as the pore pressure builds, so
// it is measured as the loading goes: the slope of q on eps_a over increments of 50 steps,
// weighted by their strain and forgotten over T_1 (a reversal, where the strain stands still,
// weighs nothing), and kept within [M / 100, M] of the modulus M measured before loading.
// T_i = 2 tau (zeta 0.71), but never below T_1 / 4, the time a wall move takes to cross the
// specimen: a faster integral would act on wave transit, not on the skeleton.
#include "dem/state_archive.hpp"

namespace liq::lab {

class ServoIntegral {
 public:
  // M the specimen's undrained axial modulus (Pa; the first estimate of K_t), alpha the servo's
  // release factor, dt the step, T1 the specimen's axial period (s).
  ServoIntegral(double M, double alpha, double dt, double T1);

  // The rate to apply for a proportional rate r_p, both capped at +-cap (1/s): the integral
  // holds no more than the cap, so it cannot wind up while the wall runs at its limit. q is the
  // delivered deviator (Pa) and height the specimen's (m) at this step; K the servo's boundary
  // stiffness (Pa per unit strain).
  double rate(double r_p, double cap, double q, double height, double K);
  double tangent_stiffness() const;              // K_t, Pa
  double T_i(double K) const;                    // s
  void checkpoint(dem::StateArchive& a);

 private:
  static constexpr long kSample = 50;  // steps per stiffness increment
  double M_, alpha_, dt_, T1_, forget_;
  double r_i_ = 0;
  double s_qe_ = 0, s_ee_ = 0;  // strain-weighted sums of dq deps and deps^2
  double q0_ = 0, h0_ = 0;
  long steps_ = 0;
};

}  // namespace liq::lab
