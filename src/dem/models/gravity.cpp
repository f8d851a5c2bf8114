#include "dem/models/gravity.hpp"

namespace liq::dem {
namespace {
const bool registered = add_effect({"gravity", Gravity::parameters(), [](const LawParams& p) {
                                      return std::unique_ptr<Effect>(std::make_unique<Gravity>(
                                          Vec3(param(p, "gx"), param(p, "gy"), param(p, "gz"))));
                                    }});
}
}  // namespace liq::dem
