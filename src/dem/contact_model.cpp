#include "dem/contact_model.hpp"

#include <cmath>

#include "dem/error.hpp"

namespace liq::dem {

double NormalSlotLaw::spring_force(const Coeff<double>& c, double overlap) const {
  ContactState<double> s{};
  s.c = c;
  s.overlap = overlap;
  s.contact_radius = overlap > 0 ? std::sqrt(c.rbar * overlap) : 0.0;
  return force(s);
}

PairCoefficients ContactModel::coefficients(double ri, double rj, double mi, double mj) const {
  PairCoefficients c;
  c.rbar = rj > 0 ? ri * rj / (ri + rj) : ri;
  c.mstar = mj > 0 ? mi * mj / (mi + mj) : mi;
  c.rigid_partner = rj == 0;
  normal->fill(c);
  tangential->fill(c);
  damping->fill(c);
  rolling->fill(c);
  return c;
}

double ContactModel::energy(const PairCoefficients& pc, double overlap, const double* h) const {
  const Coeff<double> c = coeff_of(pc);
  return normal->energy(c, overlap) + tangential->energy(c, overlap, h) +
         rolling->energy(c, h + rolling_offset());
}

void ContactModel::validate() const {
  if (!normal || !damping || !tangential || !rolling)
    throw Error("contact model needs a law in every slot (normal, damping, tangential, rolling)");
  if (history_size() > kMaxHistory)
    throw Error("contact model keeps " + std::to_string(history_size()) +
                " history values per contact; the engine allows " + std::to_string(kMaxHistory));
}

}  // namespace liq::dem
