#include "measure/coordination.hpp"

namespace liq::measure {

Coordination coordination(const std::vector<Contact>& contacts, std::size_t particles) {
  Coordination out;
  std::vector<int> per(particles, 0);
  for (const auto& c : contacts) {
    if (c.j < 0) continue;
    ++per[c.i];
    ++per[std::size_t(c.j)];
    ++out.contacts;
  }
  for (int k : per) {
    out.n0 += k == 0;
    out.n1 += k == 1;
  }
  const double N = double(particles), C = double(out.contacts);
  out.Z = particles ? 2 * C / N : 0;
  const double load_bearing = N - double(out.n0 + out.n1);
  out.Zm = load_bearing > 0 ? (2 * C - double(out.n1)) / load_bearing : 0;
  return out;
}

}  // namespace liq::measure
