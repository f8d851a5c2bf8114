// Loading fidelity in a cylinder (issue 3, acceptance 8, first half): the delivered q at every
// peak and trough, up to liquefaction, is within 2% of sigma_d of its target. The periodic quick
// config checks this too (integration/quick_cyclic_test), but a cylinder is the hard case: its
// servo gain comes from the stiffness of the wall contacts alone, far above the tangent
// stiffness of a specimen whose pore pressure is building, and a purely proportional servo
// trailed its target at the peak by 4.7% of sigma_d in this cylinder under a train load (466 Pa
// of 10 kPa, Dr 0.15; 5.1% in the paper-scale Table 2 test 1). The integral action of the cyclic
// stage (src/lab/servo_integral.hpp) is what this test checks: with it, 0.55% (55 Pa) there.
//
// The specimen: the consolidation test's cylinder (70 x 70 mm at size scale 41, ~3.7k spheres,
// the same cached density limits), Dr 0.3 (Table 2's), under a two-way 50 kPa sine (CSR 0.25;
// no static deviator). It softens over several cycles - ru 0.14, -0.19, 0.21, -0.11, 0.34, 0.01,
// 0.48, 0.10 at its 8 peaks and troughs - and liquefies by 5% double amplitude in its fifth
// cycle (N_L 4.20), so the servo is checked at 8 extrema on the way down, not at one or two (the
// loose Dr 0.15 train-load case this test used first flowed in its first cycle). At least 6 are
// asserted; the largest error is 0.22% of sigma_d (110 Pa). Without the integral action this
// case reaches 1.58%, still inside the requirement (the test checks the 2%, not the servo's
// design); the integral with its sign flipped fails it. A train-load case where the
// proportional servo alone misses 2% over several extrema does not exist in this material at
// this size: Dr 0.15-0.2 flows in the first cycle (N_L 0.18-0.54), Dr 0.25-0.3 under 20-65 kPa
// peaks stays at ru <= 0.08 over 8 cycles with errors <= 0.13% (measured 2026-12-16; the
// material is issue 14's). ~19 s per cycle: ~160 s, labelled `long` with the consolidation test
// it depends on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

TEST(LoadingFidelity, CylinderDeliversEveryPeakAndTroughUpToLiquefaction) {
  // The uncalibrated material (table2/ ships the calibrated one): its liquefaction in 8 cycles at this
  // load was measured; the check is the servo's, not the material's.
  const auto spec = lab_spec("cylinder_uncalibrated.yaml", {"specimen.diameter=0.070", "specimen.height=0.070",
                                               "specimen.size_scale=41", "specimen.relative_density=0.3",
                                               "static_shear.q=0.0", "loading.waveform=two_way_sine",
                                               "loading.amplitude=50.0e3", "loading.cycles=8",
                                               "output.vtk_cycles=[]",
                                               // its packing lasts 6 peaks and troughs (the descent's 3)
                                               "specimen.preparation=friction"});
  const double sigma_d = spec.loading.amplitude;
  const auto r = run_quiet(spec);
  ASSERT_EQ(r.status, "ok") << r.reason;
  std::printf("%ld spheres, Dr %.3f, N_L %.2f (%s; ru_peak %.3f), %zu extrema, q_error_max %.4f, %.0f s\n",
              r.particles, r.Dr_reached, r.N_L, r.primary.c_str(), r.ru_peak, r.extrema.size(), r.q_error_max,
              r.wall_seconds);
  // The check means something only if the specimen softened to liquefaction on the way, through
  // several load cycles (a cyclic test, not flow on first loading).
  EXPECT_TRUE(r.liquefied);
  EXPECT_FALSE(r.flow_first_load);
  int before = 0;
  for (const auto& row : r.extrema) {
    std::printf("  cycle %.3f: q %.1f Pa, target %.1f Pa, ru %.3f, eps_a %.4f\n", row.cycle, row.q, row.q_target,
                row.ru, row.eps_a);
    EXPECT_LT(std::abs(row.q - row.q_target), 0.02 * sigma_d) << "cycle " << row.cycle;
    EXPECT_NEAR(row.q_target, row.event == 1 ? sigma_d : -sigma_d, 1e-3 * sigma_d);
    if (row.cycle < r.N_L) ++before;
  }
  EXPECT_GE(before, 6) << "too few peaks and troughs before liquefaction to test the servo on the way";
  EXPECT_LT(r.q_error_max, 0.02);
}

}  // namespace
}  // namespace liq::test
