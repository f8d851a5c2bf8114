#include "dem/models/normal_linear.hpp"

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {

LinearNormal::LinearNormal(double kn_per_contact, double contact_modulus)
    : kn(kn_per_contact), E_c(contact_modulus) {
  if ((kn > 0) == (E_c > 0))
    throw Error("normal law 'linear': give exactly one of kn > 0 (N/m) or E_c > 0 (Pa); got kn = " +
                std::to_string(kn) + ", E_c = " + std::to_string(E_c));
}

LinearNormal::LinearNormal(const LawParams& p) : LinearNormal(param(p, "kn"), param(p, "E_c")) {}

namespace {
const bool registered = register_law<LinearNormal>();
}

}  // namespace liq::dem
