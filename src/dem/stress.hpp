#pragma once
// Love-Weber average stress from contact forces, compression positive (DESIGN.md section 3):
//   sigma_ab = (1/V) * sym( sum_c F_a l_b ),
// F the force on the second body of a contact, l the branch vector to it from the first
// (centre to centre, or centre to contact point for a wall). The one stress routine: the
// periodic-cell controllers, the lab's measures and the output all call it.
#include "dem/pair_kernel.hpp"  // ForceSums
#include "dem/types.hpp"

namespace liq::dem {

// Throws when the last force evaluation did not accumulate the virial (System::track_virial).
Mat3 love_weber_stress(const ForceSums& sums, double volume);

}  // namespace liq::dem
