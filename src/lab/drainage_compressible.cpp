// `compressible`: closed valves, a pore fluid of finite bulk modulus K_f. The fluid in the pores
// (volume n V0) takes the specimen's volume change, so u = (K_f / n) (1 - V/V0), i.e. the
// boundary holds V = V0 (1 - n u / K_f). For a linear skeleton of drained bulk modulus K this
// is Skempton's B = 1 / (1 + n K / K_f) (Skempton 1954, solid grains incompressible): du/dq =
// B times its undrained value. Stored energy n V0 u^2 / (2 K_f).
// Physical meaning: a B-value below 1 (air in the pores, a compliant system). Prior K_f in
// [6e8, 2.2e9] Pa: water's 2.2 GPa down to B = 0.98 for a skeleton of K = 30 MPa at n = 0.4
// (the lab checks B >= 0.98 before loading; the DEM skeleton's own K sets the B it implies).
// Limits: K_f constant (no gas solution), no drainage.
#include <stdexcept>
#include <string>

#include "lab/drainage.hpp"

namespace liq::lab {
namespace {

class Compressible final : public DrainageLaw {
 public:
  explicit Compressible(double fluid_modulus) : kf_(fluid_modulus) {}
  void start(double volume, double porosity) override { v0_ = volume, n_ = porosity; }
  // The boundary's fixed point V = V0 (1 - n u(V)/K_f) converges while n K/K_f < 1 (B > 0.5).
  void check_stable(double K, double) const override {
    if (n_ * K / kf_ >= 1.0)
      throw std::runtime_error("drainage 'compressible': K_f = " + std::to_string(kf_) +
                               " Pa is too soft for this skeleton (n K/K_f = " +
                               std::to_string(n_ * K / kf_) + " >= 1, K <= " +
                               std::to_string(K) + " Pa): K_f must exceed n K = " +
                               std::to_string(n_ * K) + " Pa");
  }
  void checkpoint(dem::StateArchive& a) override {
    a.value("volume0", v0_);
    a.value("porosity", n_);
    a.value("u", u_);
  }
  double target_volume(double u, double) override {
    u_ = u;
    return v0_ * (1.0 - n_ * u / kf_);
  }
  double stored() const override { return 0.5 * n_ * v0_ * u_ * u_ / kf_; }

 private:
  double kf_, v0_ = 0, n_ = 0, u_ = 0;
};

dem::ParamInfo fluid_modulus() {
  dem::ParamInfo p{"K_f", "Pa", 1e5, 1e11, 2.2e9, false, "pore fluid bulk modulus"};
  p.prior_lo = 6e8, p.prior_hi = 2.2e9;
  return p;
}

const bool registered = register_drainage(
    {"compressible", {fluid_modulus()}, false, "closed valves, pore fluid of bulk modulus K_f"},
    [](const dem::LawParams& p) { return std::make_unique<Compressible>(dem::param(p, "K_f")); });

}  // namespace
}  // namespace liq::lab
