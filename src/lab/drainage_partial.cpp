// `partial`: an incompressible pore fluid that flows out through the specimen's ends (the
// drainage lines of a triaxial cell), lumped into the first mode of Terzaghi's consolidation
// (Terzaghi 1943; two-way drainage of a specimen of height H): the volume falls as
//   dV/dt = -V kappa u,   kappa = pi^2 k / (gamma_w H^2)   (1/(Pa s)),
// k the hydraulic conductivity (m/s), gamma_w = 9810 N/m3, H the lab specimen's height (not the
// scaled DEM cell's: the physical drainage path). For a linear skeleton of drained bulk modulus
// K this is a first-order relaxation of u with tau = 1/(K kappa) = H^2 / (pi^2 c_v),
// c_v = k K / gamma_w: under a sinusoidal q, u/q = (undrained du/dq) i w tau / (1 + i w tau).
// Time runs on the engine's physical clock (a drainage time is physical). Dissipated energy:
// the work of u on the expelled fluid, sum of u^2 kappa V dt.
// Physical meaning: valves not quite closed, membrane leakage, a loading slow enough to drain.
// Prior k in [0, 6.5e-9] m/s: closed valves let a held pore pressure relax by at most 2% per
// cycle, 1 - exp(-T/tau) <= 0.02 at 0.5 Hz (tau >= 99 s for H = 0.14 m and K = 30 MPa).
// Limits: one mode (the pressure profile's shape is fixed), no fluid compressibility; the
// explicit step needs K kappa dt_phys << 1 (checked at the start of loading).
#include "lab/drainage.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace liq::lab {
namespace {

constexpr double kGammaW = 9810.0;  // N/m3

class Partial final : public DrainageLaw {
 public:
  Partial(double permeability, double height)
      : kappa_(std::numbers::pi * std::numbers::pi * permeability / (kGammaW * height * height)) {}
  void start(double volume, double) override { v_ = volume; }
  // The explicit update relaxes u by K kappa dt_phys per step: it must stay well below 1.
  void check_stable(double K, double dt_phys) const override {
    if (K * kappa_ * dt_phys >= 0.5)
      throw std::runtime_error("drainage 'partial': the drainage time 1/(K kappa) = " +
                               std::to_string(1.0 / (K * kappa_)) + " s is not resolved by the " +
                               "physical step " + std::to_string(dt_phys) + " s (K <= " +
                               std::to_string(K) + " Pa); lower the permeability");
  }
  void checkpoint(dem::StateArchive& a) override {
    a.value("volume", v_);
    a.value("drained", drained_);
  }
  double target_volume(double u, double dt_phys) override {
    const double dv = v_ * kappa_ * u * dt_phys;  // expelled this step
    drained_ += u * dv;
    v_ -= dv;
    return v_;
  }
  double drained() const override { return drained_; }

 private:
  double kappa_, v_ = 0, drained_ = 0;
};

std::vector<dem::ParamInfo> params() {
  dem::ParamInfo k{"permeability", "m/s", 0.0, 1.0, 0.0, true, "hydraulic conductivity k"};
  k.prior_lo = 0.0, k.prior_hi = 6.5e-9;
  dem::ParamInfo h{"height", "m", 1e-3, 10.0, 0.14, false,
                   "the lab specimen's height, drained at both ends (paper: 140 mm)"};
  return {k, h};
}

const bool registered = register_drainage(
    {"partial", params(), true, "drains through the ends with hydraulic conductivity k"},
    [](const dem::LawParams& p) {
      return std::make_unique<Partial>(dem::param(p, "permeability"), dem::param(p, "height"));
    });

}  // namespace
}  // namespace liq::lab
