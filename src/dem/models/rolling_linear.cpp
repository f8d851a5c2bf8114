#include "dem/models/rolling_linear.hpp"

#include <cmath>
#include <string>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

LinearRolling::LinearRolling(double rolling_friction) : mu_r(rolling_friction) {
  if (!(mu_r >= 0) || !std::isfinite(mu_r))
    throw Error("rolling law 'rrlinear': mu_r must be finite and >= 0, got " +
                std::to_string(mu_r));
}

LinearRolling::LinearRolling(const LawParams& p) : LinearRolling(param(p, "mu_r")) {}

namespace {
const bool registered = register_law<LinearRolling>();
}

}  // namespace liq::dem
