#include "measure/force_chains.hpp"

namespace liq::measure {

ForceChains force_chains(const std::vector<Contact>& contacts) {
  ForceChains out;
  if (contacts.empty()) return out;
  double sum = 0;
  for (const auto& c : contacts) sum += c.fn;
  out.mean_fn = sum / double(contacts.size());
  for (const auto& c : contacts) (c.fn > out.mean_fn ? out.strong : out.weak) += 1;
  return out;
}

}  // namespace liq::measure
