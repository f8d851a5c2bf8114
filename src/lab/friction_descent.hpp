#pragma once
// Preparation by friction descent (DESIGN.md section 4; the method of YADE's triaxial scripts,
// made to stop at a void ratio): the cloud is compressed to sigma'_3c at the friction the
// density-limit table gives for the target (once more, looser, if it came out denser), then, if
// it is looser than the target, the friction is lowered in steps under the servo, the packing
// relaxing at each. Its void ratio falls with the friction, but in jumps: it holds while the
// friction falls, then collapses. So each step starts from the saved state of the last one
// that stayed looser than the target, and a step that overshoots is undone and taken again at
// half the size. One or two compressions instead of one per trial friction.
#include "lab/density_limits.hpp"
#include "lab/replica.hpp"
#include "lab/specimen.hpp"

namespace liq::lab {

// The descent's first compression: the cloud compressed to sigma3 at the friction the table
// gives for e_target. It is the whole of the fixed_friction preparation, so the two methods
// share it to the bit where the descent stops there.
Specimen first_compression(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n, double sigma3,
                           const DensityLimits& limits, double e_target);

// A specimen at e_target within `tolerance` (void ratio) if the descent gets there, else the
// closest state it reached; attempts counts the compressions (1, or 2 when the first came out
// denser than the target), descent_steps the friction steps taken (undone ones included). Its
// friction is still mu_prep (restore_material_friction ends the preparation).
Specimen prepare_by_friction_descent(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n,
                                     double sigma3, const DensityLimits& limits, double e_target,
                                     double tolerance, Progress& progress);

}  // namespace liq::lab
