#include "dem/stress.hpp"

#include "dem/error.hpp"

namespace liq::dem {

Mat3 love_weber_stress(const ForceSums& sums, double volume) {
  if (!sums.has_virial)
    throw Error("stress requested but the contact virial was not accumulated; "
                "call System::track_virial(true) before the force evaluation");
  if (!(volume > 0)) throw Error("Love-Weber stress needs a volume > 0 m3");
  return 0.5 * (sums.virial + sums.virial.transpose()) / volume;
}

}  // namespace liq::dem
