#include "dem/models/normal_hertz.hpp"

#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

HertzNormal::HertzNormal(double shear_modulus, double poisson) : G(shear_modulus), nu(poisson) {
  if (!(G > 0) || !std::isfinite(G))
    throw Error("normal law 'hertz': G must be finite and > 0 Pa, got " + std::to_string(G));
  if (!(nu >= 0 && nu < 0.5))
    throw Error("normal law 'hertz': nu must be in [0, 0.5), got " + std::to_string(nu));
}

HertzNormal::HertzNormal(const LawParams& p) : HertzNormal(param(p, "G"), param(p, "nu")) {}

namespace {
const bool registered = register_law<HertzNormal>();
}

}  // namespace liq::dem
