#include "dem/models/tangential_coulomb.hpp"

#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

CoulombTangential::CoulombTangential(double ks_per_contact, double kn_over_ks, double friction)
    : ks(ks_per_contact), kappa(kn_over_ks), mu(friction) {
  if ((ks > 0) == (kappa > 0))
    throw Error("tangential law 'coulomb': give exactly one of ks > 0 (N/m) or kappa > 0; got ks = " +
                std::to_string(ks) + ", kappa = " + std::to_string(kappa));
  if (!(mu >= 0) || !std::isfinite(mu))
    throw Error("tangential law 'coulomb': mu must be finite and >= 0, got " + std::to_string(mu));
}

CoulombTangential::CoulombTangential(const LawParams& p)
    : CoulombTangential(param(p, "ks"), param(p, "kappa"), param(p, "mu")) {}

namespace {
const bool registered = register_law<CoulombTangential>();
}

}  // namespace liq::dem
