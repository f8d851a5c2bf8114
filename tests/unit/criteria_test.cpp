// Liquefaction criteria on prescribed strain and ru signals whose crossings are known in closed
// form (src/lab/criteria.hpp): the count is taken at the crossing, double amplitude over any half
// cycle (not in fixed phase windows), single amplitude about the cycle's mean (not the drift),
// and a criterion met before the first load reversal is flow on first loading.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "lab/criteria.hpp"

namespace liq::lab {
namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;

io::CriteriaSpec spec(const std::string& primary) {
  io::CriteriaSpec s;
  s.primary = primary;
  s.ru = 0.95, s.double_amplitude = 0.05, s.single_amplitude = 0.025, s.peak_strain = 0.025;
  return s;
}

// Drives the criteria as the cyclic stage does: the load q = sin(2 pi c) reverses where its
// slope changes sign, seen at the first step past the extremum.
LiquefactionCriteria drive(const std::string& primary, double cycles, double dc,
                           const std::function<double(double)>& eps, const std::function<double(double)>& ru) {
  LiquefactionCriteria crit(spec(primary), true);
  double q_prev = 0, slope_prev = 0;
  const long steps = long(std::llround(cycles / dc));
  for (long k = 0; k <= steps; ++k) {
    const double c = double(k) * dc, q = std::sin(kTwoPi * c), slope = q - q_prev;
    crit.update(c, ru(c), eps(c), k > 1 && slope * slope_prev < 0);
    if (slope != 0) slope_prev = slope;
    q_prev = q;
  }
  return crit;
}

double zero(double) { return 0; }

// A step of 1e-4 cycles puts every crossing between two steps: linear interpolation of a smooth
// signal over one step is exact to O(dc^2) = 1e-8 of a cycle; the step itself is 1e-4.
constexpr double kStep = 1e-4, kTol = 1e-6;

TEST(Criteria, CountIsTakenAtTheCrossing) {
  // ru = 0.1 c meets 0.95 at c = 9.5 exactly (a linear signal interpolates exactly). A step of
  // 3e-4 cycles does not land on 9.5: a count taken at the first step past it would be 9.5003.
  const auto crit = drive("ru", 12, 3e-4, zero, [](double c) { return 0.1 * c; });
  ASSERT_TRUE(crit.ru.met());
  EXPECT_NEAR(crit.ru.cycle, 9.5, 1e-9);
}

TEST(Criteria, DoubleAmplitudeOverAnyHalfCycle) {
  // Strain in phase with the load, amplitude 1.8% for c < 0.5 and 3% after (continuous: sin = 0
  // at c = 0.5). The first swing of 5% runs from the trough at 0.75 (-3%) up through +2%:
  // c = 1 + asin(2/3)/(2 pi) = 1.11612. A window fixed on whole cycles ([1, 2)) would miss it
  // and first see 5% on the way down from the peak at 1.25, at 1.5 + asin(2/3)/(2 pi).
  const auto eps = [](double c) { return (c < 0.5 ? 0.018 : 0.03) * std::sin(kTwoPi * c); };
  const auto crit = drive("double_amplitude", 3, kStep, eps, zero);
  ASSERT_TRUE(crit.double_amplitude.met());
  EXPECT_NEAR(crit.double_amplitude.cycle, 1 + std::asin(2.0 / 3.0) / kTwoPi, kTol);
  EXPECT_NEAR(crit.da_peak, 0.06, 1e-6);
}

TEST(Criteria, SingleAmplitudeAboutTheCycleMeanNotTheDrift) {
  // A pure 3% sine: |eps| = 2.5% first at c = asin(5/6)/(2 pi) (the mean is 0 before a cycle).
  const auto sine = drive("single_amplitude", 2, kStep, [](double c) { return 0.03 * std::sin(kTwoPi * c); }, zero);
  ASSERT_TRUE(sine.single_amplitude.met());
  EXPECT_NEAR(sine.single_amplitude.cycle, std::asin(5.0 / 6.0) / kTwoPi, kTol);
  // A 1% sine on a drift of 1% per cycle: the strain reaches 10%, so the peak-strain criterion
  // is met (at 2.5%), but about the last cycle's mean (centred up to 1.5 cycles back, so up to
  // 1.5% of drift) the amplitude stays below 1% + 1.5% = 2.5%: single amplitude is never met.
  const auto drift = drive("single_amplitude", 10, kStep, [](double c) { return 0.01 * c + 0.01 * std::sin(kTwoPi * c); }, zero);
  EXPECT_TRUE(drift.peak_strain.met());
  EXPECT_FALSE(drift.single_amplitude.met());
  EXPECT_LT(drift.sa_peak, 0.025);
  EXPECT_GT(drift.sa_peak, 0.01);  // the amplitude about the mean is seen
}

TEST(Criteria, FlowOnFirstLoadingIsTold) {
  // Peak strain 2.5% met at c = 0.1, before the load's first peak at 0.25: flow on first load.
  const auto flow = drive("peak_strain", 1, kStep, [](double c) { return 0.25 * c; }, zero);
  ASSERT_TRUE(flow.primary_met());
  EXPECT_NEAR(flow.primary_cycle(), 0.1, kTol);
  EXPECT_TRUE(flow.flow_first_load());
  // Met at c = 0.4, after the first reversal: a cyclic count.
  const auto cyclic = drive("peak_strain", 1, kStep, [](double c) { return 0.0625 * c; }, zero);
  ASSERT_TRUE(cyclic.primary_met());
  EXPECT_NEAR(cyclic.primary_cycle(), 0.4, kTol);
  EXPECT_FALSE(cyclic.flow_first_load());
  // Not met at all: no flow.
  EXPECT_FALSE(drive("peak_strain", 1, kStep, zero, zero).flow_first_load());
}

TEST(Criteria, FlowOnFirstLoadingIsToldWhenThePrimaryComesLater) {
  // A two-way wave's specimen runs away before the load's first peak: eps = 0.125 c reaches the
  // single amplitude of 2.5% at c = 0.2, before the reversal at 0.25; its primary, 5% double
  // amplitude, is met only at c = 0.4 (Table 2's test 6 at 40 T_1: 2.5% at 0.238, 5% at 0.30).
  const auto crit = drive("double_amplitude", 1, kStep, [](double c) { return 0.125 * c; }, zero);
  ASSERT_TRUE(crit.primary_met());
  EXPECT_NEAR(crit.single_amplitude.cycle, 0.2, kTol);
  EXPECT_NEAR(crit.primary_cycle(), 0.4, kTol);
  EXPECT_TRUE(crit.flow_first_load());
  // The same primary count after a cyclic build-up of strain: 2.5% single amplitude after the
  // reversal, no flow. eps = 0.03 sin(2 pi c) for c >= 0.25 grows from 1% at the first peak.
  const auto cyclic = drive("double_amplitude", 2, kStep, [](double c) {
    return (c < 0.25 ? 0.01 : 0.03) * std::sin(kTwoPi * c) + (c < 0.25 ? 0.0 : -0.02); }, zero);
  ASSERT_TRUE(cyclic.primary_met());
  ASSERT_TRUE(cyclic.single_amplitude.met());
  EXPECT_GT(cyclic.single_amplitude.cycle, 0.25);
  EXPECT_FALSE(cyclic.flow_first_load());
}

}  // namespace
}  // namespace liq::lab
