// Consolidation of the cylinder, plates and a lateral wall as the paper's (issue 3,
// acceptance 2): see consolidation_check.hpp.
#include "support/consolidation_check.hpp"

namespace liq::test {
namespace {

TEST(Consolidation, CylinderReachesStressAndDensity) {
  // As short as it is wide and at a coarser size scale to keep the test short (~3.8k
  // spheres): D/d50 = 12, so the measurement sphere 3 d50 from every wall has a radius of
  // 3 d50. Its porosity alone scatters by ~0.1 in Dr from one packing to the next (seen in the
  // preparation attempts), which is why the preparation corrects its friction per seed;
  // paper-scale cylinders (D/d50 = 14, H/d50 = 28) measure in five overlapping spheres of 4 d50.
  check_seeds("table2/1.yaml", {"specimen.diameter=0.070", "specimen.height=0.070", "specimen.size_scale=41"});
}

}  // namespace
}  // namespace liq::test
