#include "lab/servo_integral.hpp"

#include <algorithm>
#include <cmath>

namespace liq::lab {

ServoIntegral::ServoIntegral(double M, double alpha, double dt, double T1)
    : M_(M), alpha_(alpha), dt_(dt), T1_(T1), forget_(std::exp(-double(kSample) * dt / T1)) {}

void ServoIntegral::checkpoint(dem::StateArchive& a) {
  const dem::StateArchive::Scope scope(a, "servo_integral");
  for (auto [name, x] : {std::pair{"M", &M_}, {"alpha", &alpha_}, {"dt", &dt_}, {"T1", &T1_}, {"forget", &forget_},
                         {"r_i", &r_i_}, {"s_qe", &s_qe_}, {"s_ee", &s_ee_}, {"q0", &q0_}, {"h0", &h0_}})
    a.value(name, *x);
  a.value("steps", steps_);
}

double ServoIntegral::tangent_stiffness() const {
  // Until the specimen has strained, the modulus measured before loading. A flowing specimen
  // (slope near zero or negative) is held at M / 100, where T_i is a few T_1: the integral keeps
  // adapting within a fraction of the loading period (T_sim >= 20 T_1) instead of freezing the
  // rate of the last stiff moment (at M / 1e4 it held that rate through the flow and the
  // delivered q ran ~700 Pa off its falling target).
  if (!(s_ee_ > 0)) return M_;
  return std::clamp(s_qe_ / s_ee_, 1e-2 * M_, M_);
}

double ServoIntegral::T_i(double K) const {
  const double tau = K * dt_ / (alpha_ * tangent_stiffness());
  return std::max(2 * tau, 0.25 * T1_);
}

double ServoIntegral::rate(double r_p, double cap, double q, double height, double K) {
  if (steps_++ % kSample == 0) {
    if (steps_ > 1) {
      const double dq = q - q0_, de = (h0_ - height) / h0_;  // compression positive
      s_qe_ = forget_ * s_qe_ + dq * de;
      s_ee_ = forget_ * s_ee_ + de * de;
    }
    q0_ = q;
    h0_ = height;
  }
  r_i_ = std::clamp(r_i_ + r_p * dt_ / T_i(K), -cap, cap);
  return std::clamp(r_p + r_i_, -cap, cap);
}

}  // namespace liq::lab
