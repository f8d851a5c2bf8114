#include "dem/models/tangential_rate.hpp"

#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

RateTangential::RateTangential(double ks_per_contact, double kn_over_ks, double mu0,
                               double rate_a, double slip_ref)
    : ks(ks_per_contact), kappa(kn_over_ks), mu(mu0), a(rate_a), v_ref(slip_ref) {
  if ((ks > 0) == (kappa > 0))
    throw Error("tangential law 'rate_friction': give exactly one of ks > 0 (N/m) or kappa > 0; "
                "got ks = " + std::to_string(ks) + ", kappa = " + std::to_string(kappa));
  if (!(mu >= 0) || !std::isfinite(mu))
    throw Error("tangential law 'rate_friction': mu must be finite and >= 0, got " +
                std::to_string(mu));
  if (!(v_ref > 0))
    throw Error("tangential law 'rate_friction': v_ref must be > 0 m/s, got " +
                std::to_string(v_ref));
}

RateTangential::RateTangential(const LawParams& p)
    : RateTangential(param(p, "ks"), param(p, "kappa"), param(p, "mu"), param(p, "a"),
                     param(p, "v_ref")) {}

namespace {
const bool registered = register_law<RateTangential>();
}

}  // namespace liq::dem
