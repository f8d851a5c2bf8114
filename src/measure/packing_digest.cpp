#include "measure/packing_digest.hpp"

#include <cstdio>
#include <vector>

#include "stats/hash.hpp"

namespace liq::measure {

std::string packing_digest(const dem::Particles& p) {
  std::vector<std::size_t> at(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) at[p.id[i]] = i;  // ids are 0..n-1
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k < p.size(); ++k) h = stats::hash64(p.s[at[k]].x.a, 4 * sizeof(double), h);
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(stats::finalise(h)));
  return b;
}

}  // namespace liq::measure
