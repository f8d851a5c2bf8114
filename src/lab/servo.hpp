#pragma once
// Servo control of the specimen boundary (paper 3.3; DESIGN.md section 4). Per axis (axial,
// lateral) either a target stress or a prescribed strain rate. For stress control the strain
// rate is
//   deps/dt = alpha * (sigma - sigma_target) / (K * dt),
// K the boundary stiffness dsigma/deps from the current contacts (for a wall, K = kn Nc
// H/(2A): PFC's G = alpha A/(kn Nc dt)), so that a step removes the fraction alpha of the error.
// Rates are capped at max_strain_per_step/dt: a wall with no contacts cannot rush ahead.
#include "dem/state_archive.hpp"
#include "lab/servo_integral.hpp"
#include "lab/triaxial_cell.hpp"

namespace liq::lab {

struct AxisControl {
  enum class Mode { stress, rate };
  Mode mode = Mode::stress;
  double value = 0;  // Pa (stress) or 1/s (rate), compression positive
  static AxisControl stress(double sigma) { return {Mode::stress, sigma}; }
  static AxisControl rate(double r) { return {Mode::rate, r}; }
};

struct ServoSettings {
  double alpha = 0.5;
  double max_strain_per_step = 1e-5;
  long stiffness_every = 50;  // steps between stiffness updates
};

class Servo {
 public:
  Servo(TriaxialCell& cell, ServoSettings settings) : cell_(cell), s_(settings) {}
  // Sets the cell's rates for the coming step from the stresses of the last force evaluation.
  void apply(const Stresses& now, AxisControl axial, AxisControl lateral);
  // Constant volume: axial servo (stress or rate), lateral follows to keep volume0. With an
  // integral, a stress-controlled axis gets its integral action too (servo_integral.hpp).
  void apply_undrained(const Stresses& now, AxisControl axial, double volume0,
                       ServoIntegral* integral = nullptr);
  double axial_rate() const { return axial_rate_; }  // last applied, 1/s
  const ServoSettings& settings() const { return s_; }
  void checkpoint(dem::StateArchive& a);  // its stiffness estimates and their age

 private:
  double rate_for(const AxisControl& c, double sigma, double stiffness) const;
  double cap() const { return s_.max_strain_per_step / cell_.system().dt(); }  // 1/s
  void refresh();

  TriaxialCell& cell_;
  ServoSettings s_;
  long calls_ = 0;
  double k_[3] = {0, 0, 0};  // boundary stiffness per axis (0, 1 lateral; 2 axial)
  double axial_rate_ = 0;
};

// The equilibrium check recorded at every stage change (DESIGN.md section 4).
struct Equilibrium {
  double stress_error = 0;      // max |sigma - target| / target over the stress-controlled axes
  double unbalanced_ratio = 0;  // mean |net force| / mean contact normal force
  double kinetic = 0;           // J
};
double unbalanced_ratio(const dem::System& s);

}  // namespace liq::lab
