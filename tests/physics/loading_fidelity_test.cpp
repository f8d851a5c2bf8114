// Loading fidelity in a cylinder (issue 3, acceptance 8, first half): the delivered q at every
// peak and trough, up to liquefaction, is within 2% of sigma_d of its target. The periodic quick
// config checks this too (integration/quick_cyclic_test), but a cylinder is the hard case: its
// servo gain comes from the stiffness of the wall contacts alone, far above the tangent
// stiffness of a specimen whose pore pressure is building, and a purely proportional servo
// trailed its target at the peak by 4.7% of sigma_d here (466 Pa; 5.1% in the paper-scale Table
// 2 test 1). The integral action of the cyclic stage (src/lab/servo_integral.hpp) is what this
// test checks: with it, 0.55% (55 Pa).
//
// The specimen: the consolidation test's cylinder (70 x 70 mm at size scale 41, ~3.7k spheres,
// the same cached density limits), loose (Dr 0.15), under Table 2 test 1's train load (q_s
// 30 kPa + sigma_d 10 kPa biased sine), which makes it flow in its first cycle: the peak is
// taken where the skeleton has softened most, and the run is short.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

TEST(LoadingFidelity, CylinderDeliversEveryPeakAndTroughUpToLiquefaction) {
  const auto spec = lab_spec("table2/1.yaml", {"specimen.diameter=0.070", "specimen.height=0.070",
                                               "specimen.size_scale=41", "specimen.relative_density=0.15",
                                               "loading.cycles=10", "output.vtk_cycles=[]"});
  const double sigma_d = spec.loading.amplitude, q_s = spec.static_shear.q;
  const auto r = run_quiet(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  std::printf("%ld spheres, Dr %.3f, N_L %.2f (ru_peak %.3f), %zu extrema, q_error_max %.4f\n",
              r.particles, r.Dr_reached, r.N_L, r.ru_peak, r.extrema.size(), r.q_error_max);
  // The check means something only if the specimen softened to liquefaction on the way.
  EXPECT_TRUE(r.liquefied);
  ASSERT_FALSE(r.extrema.empty());
  for (const auto& row : r.extrema) {
    std::printf("  cycle %.3f: q %.1f Pa, target %.1f Pa, ru %.3f\n", row.cycle, row.q, row.q_target, row.ru);
    EXPECT_LT(std::abs(row.q - row.q_target), 0.02 * sigma_d) << "cycle " << row.cycle;
    EXPECT_NEAR(row.q_target, row.event == 1 ? q_s + sigma_d : q_s - sigma_d, 1e-3 * sigma_d);
  }
  EXPECT_LT(r.q_error_max, 0.02);
}

}  // namespace
}  // namespace liq::test
