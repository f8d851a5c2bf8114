// Consolidation of the cylinder, plates and a lateral wall as the paper's (issue 3,
// acceptance 2): see consolidation_check.hpp.
#include "support/consolidation_check.hpp"

namespace liq::test {
namespace {

TEST(Consolidation, CylinderReachesStressAndDensity) {
  // As short as it is wide and at a coarser size scale to keep the test short (~3.8k
  // spheres): D/d50 = 12, so the core 3 d50 inside every wall is 3 d50 in radius and 6 d50
  // high (~200 particles). Its void ratio still scatters by ~0.05 in Dr (sd) between packings
  // at one preparation friction, which is why the preparation corrects its friction per seed.
  // H = D is the most core per particle at this cost (core volume ~ (D/2 - 3)^2 (H - 6) for
  // D^2 H particles); the paper's 70 x 140 mm cylinder at D/d50 = 14 has a core 4 d50 by 22 d50.
  // The mechanics are the servo's and the walls', so the material stays the uncalibrated one these
  // figures were measured with (configs/cylinder_uncalibrated.yaml; table2/ ships the calibrated one).
  check_seeds("cylinder_uncalibrated.yaml", {"specimen.diameter=0.070", "specimen.height=0.070",
                                             "specimen.size_scale=41"});
}

}  // namespace
}  // namespace liq::test
