#pragma once
// Strong and weak force chains (paper 4.4): contacts carrying more than the mean normal force
// are strong, the others weak.
#include <vector>

#include "measure/contacts.hpp"

namespace liq::measure {

struct ForceChains {
  long strong = 0, weak = 0;
  double mean_fn = 0;  // N
};

ForceChains force_chains(const std::vector<Contact>& contacts);

}  // namespace liq::measure
