#include "dem/models/damping_viscous.hpp"

#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

ViscousDamping::ViscousDamping(double beta_normal, double beta_shear, Mode m)
    : beta_n(beta_normal), beta_s(beta_shear), mode(m) {
  // beta = 1 is critical damping; the closed forms (and PFC) need beta < 1 for e > 0.
  if (!(beta_n >= 0 && beta_n < 1) || !(beta_s >= 0 && beta_s < 1))
    throw Error("damping law 'viscous': beta_n and beta_s must lie in [0, 1); got beta_n = " +
                std::to_string(beta_n) + ", beta_s = " + std::to_string(beta_s));
}

ViscousDamping::ViscousDamping(const LawParams& p)
    : ViscousDamping(param(p, "beta_n"), param(p, "beta_s"),
                     option(p, "mode") == "no_tension" ? Mode::no_tension : Mode::full) {}

namespace {
const bool registered = register_law<ViscousDamping>();
}

}  // namespace liq::dem
