#include "dem/models/tangential_mindlin.hpp"

#include <cmath>
#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

MindlinTangential::MindlinTangential(double shear_modulus, double poisson, double friction)
    : G(shear_modulus), nu(poisson), mu(friction) {
  if (!(G > 0) || !std::isfinite(G))
    throw Error("tangential law 'mindlin': G must be finite and > 0 Pa, got " + std::to_string(G));
  if (!(nu >= 0 && nu < 0.5))
    throw Error("tangential law 'mindlin': nu must be in [0, 0.5), got " + std::to_string(nu));
  if (!(mu >= 0) || !std::isfinite(mu))
    throw Error("tangential law 'mindlin': mu must be finite and >= 0, got " + std::to_string(mu));
}

MindlinTangential::MindlinTangential(const LawParams& p)
    : MindlinTangential(param(p, "G"), param(p, "nu"), param(p, "mu")) {}

namespace {
const bool registered = register_law<MindlinTangential>();
}

}  // namespace liq::dem
