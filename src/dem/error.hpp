#pragma once
// One exception type for bad input to the engine API and for numerical breakdown, so callers
// (a replica, a test) can report the reason instead of carrying on with NaNs.
#include <stdexcept>
#include <string>

namespace liq::dem {
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};
}  // namespace liq::dem
