#include "lab/servo.hpp"

#include <algorithm>
#include <cmath>

namespace liq::lab {

void Servo::refresh() {
  if (calls_++ % s_.stiffness_every == 0)
    for (int a = 0; a < 3; ++a) k_[a] = cell_.stiffness(a);
}

double Servo::rate_for(const AxisControl& c, double sigma, double k) const {
  const double dt = cell_.system().dt();
  const double cap = this->cap();
  if (c.mode == AxisControl::Mode::rate) return c.value;
  // Too much stress: the boundary backs off (negative compression rate), and vice versa.
  const double r = k > 0 ? s_.alpha * (c.value - sigma) / (k * dt) : (c.value > sigma ? cap : -cap);
  return std::clamp(r, -cap, cap);
}

void Servo::apply(const Stresses& now, AxisControl axial, AxisControl lateral) {
  refresh();
  axial_rate_ = rate_for(axial, now.axial, k_[2]);
  if (cell_.independent_lateral_axes())
    cell_.set_rates(axial_rate_, rate_for(lateral, now.lateral_x, k_[0]),
                    rate_for(lateral, now.lateral_y, k_[1]));
  else
    cell_.set_rates(axial_rate_, rate_for(lateral, now.radial, k_[0]));
}

void Servo::apply_undrained(const Stresses& now, AxisControl axial, double volume0,
                            ServoIntegral* integral) {
  refresh();
  axial_rate_ = rate_for(axial, now.axial, k_[2]);
  if (integral && axial.mode == AxisControl::Mode::stress)
    axial_rate_ = integral->rate(axial_rate_, cap(), now.q(), cell_.height(), k_[2]);
  cell_.set_constant_volume_rates(axial_rate_, volume0);
}

void Servo::checkpoint(dem::StateArchive& a) {
  const dem::StateArchive::Scope scope(a, "servo");
  a.value("calls", calls_);
  a.value("stiffness", k_);
  a.value("axial_rate", axial_rate_);
}

double unbalanced_ratio(const dem::System& s) {
  const auto& pl = s.pairs();
  const auto& normal = *s.particle_model().normal;
  double f = 0;
  long c = 0;
  for (std::size_t k = 0; k < pl.count; ++k)
    if (pl.touching(k)) {
      f += normal.spring_force(dem::coeff_of(pl.coefficients(k)), pl.overlap(k));
      ++c;
    }
  return c && f > 0 ? s.mean_unbalanced_force() / (f / double(c)) : 0.0;
}

}  // namespace liq::lab
