#pragma once
// Coordination numbers (paper 4.2): Z = 2C/N, and Thornton's mechanical coordination number
//   Zm = (2C - N1)/(N - N0 - N1),
// N0, N1 the particles with no and with one contact: rattlers and danglers carry no load.
// Zm >= Z whenever Z >= 1 (DESIGN.md section 4; the paper's text claims the opposite order).
// Counted over particle-particle contacts.
#include <cstddef>
#include <vector>

#include "measure/contacts.hpp"

namespace liq::measure {

struct Coordination {
  double Z = 0;
  double Zm = 0;
  long contacts = 0;  // C
  long n0 = 0, n1 = 0;
};

Coordination coordination(const std::vector<Contact>& contacts, std::size_t particles);

}  // namespace liq::measure
