#include "lab/fingerprint.hpp"

#include <cstdio>

namespace liq::lab {

std::string Fingerprint::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

}  // namespace liq::lab
