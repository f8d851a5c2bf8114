// Monotonic CU test to 5% (issue 3, acceptance 9): the q-eps_a and du-eps_a curves are
// recorded up to the target strain at constant volume, and the result's peak q and initial
// modulus agree with those curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

TEST(MonotonicCU, CurvesPeakStrengthAndInitialModulus) {
  const auto r = run_quiet(lab_spec("monotonic_cu.yaml"));
  ASSERT_EQ(r.status, "ok") << r.reason;
  ASSERT_GT(r.series.size(), 400u);  // one record every 1e-4 strain to 5%
  const auto& last = r.series.back();
  std::printf("%zu records to eps_a %.4f: peak q %.1f kPa, initial modulus %.1f MPa, du at 5%% "
              "%.1f kPa, |eps_v| max %.1e\n", r.series.size(), last.eps_a, r.peak_q / 1e3,
              r.initial_modulus / 1e6, last.du / 1e3, r.eps_v_max);
  EXPECT_GE(last.eps_a, 0.05 - 1e-4);  // the last record is within one interval of 5%
  EXPECT_LT(r.eps_v_max, 1e-5);        // undrained: constant volume throughout

  // Peak q: the result takes it at every step, the curve every 1e-4 strain, so the curve's
  // maximum is at most the result and, q being smooth on that scale, within 2% of it.
  double q_max = 0;
  for (const auto& s : r.series) q_max = std::max(q_max, s.q);
  EXPECT_LE(q_max, r.peak_q);
  EXPECT_GT(q_max, 0.98 * r.peak_q);

  // Initial modulus: the result's slope of q over the first 0.05% (every step) against the
  // least-squares slope of the recorded points there (6 points: 20% covers their dynamic noise).
  const double q0 = r.series.front().q;
  double sxy = 0, sxx = 0;
  for (const auto& s : r.series)
    if (s.eps_a > 0 && s.eps_a <= 5e-4) sxy += s.eps_a * (s.q - q0), sxx += s.eps_a * s.eps_a;
  ASSERT_GT(sxx, 0.0);
  EXPECT_GT(r.initial_modulus, 0.0);
  EXPECT_NEAR(sxy / sxx, r.initial_modulus, 0.2 * r.initial_modulus);

  // The du-eps_a curve: pore pressure from the lateral stress drop, consistent with ru.
  for (const auto& s : r.series) EXPECT_NEAR(s.ru * r.sigma3c, s.du, 1e-6 * r.sigma3c);
}

}  // namespace
}  // namespace liq::test
