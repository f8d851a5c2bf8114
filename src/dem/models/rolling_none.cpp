#include "dem/models/rolling_none.hpp"

#include "dem/models/registry.hpp"

namespace liq::dem {
namespace {
const bool registered = register_law<NoRolling>();
}
}  // namespace liq::dem
