// The coverage study of bench/coverage at 300 draws per cell (issue 11, item 4): the same code
// (stats/coverage.hpp, through the summary's own median estimator) on the 3 x 3 grid of 4, 8,
// 12 packings x 0, 25, 50% censored. Count campaigns, not conditions: the three CSR levels of
// a campaign share its packings. With 300 campaigns a cell's coverage has a binomial sd of
// 1.3% at 95%, so the floor of 91% per cell is 3 sd below; the cells with 50% censored sit
// near 97.5% (the profile's price there, see the full study), so there is no per-cell cap.
// A cell's tail may reach 6%: for a true 2.5%, P(Bin(300, 0.025) > 18) = 2.4e-4 per check. Pooled
// over ~2,700 campaigns the window is 91-99% and each tail <= 4% (4.9 sd above 2.5%). The full
// study (bench/coverage/run.sh, 4000 draws) holds them to 93-97% pooled and, per cell, >= 91%
// with each tail <= 3.5%.
#include <gtest/gtest.h>

#include <string>

#include "stats/coverage.hpp"

namespace liq::stats {
namespace {

TEST(CoverageStudy, NominalOnTheGrid) {
  std::vector<CellResult> cells;
  for (const CoverageCell& cell : coverage_grid()) cells.push_back(run_coverage_cell(cell, 300, 20260311));
  bool pass = false;
  const std::string report = coverage_report(cells, CoverageCriteria{0.91, 0.99, 0.91, 0.04, 0.06}, pass);
  std::printf("%s", report.c_str());
  EXPECT_TRUE(pass) << report;

  Tally pooled[3];
  for (const auto& c : cells) {
    const Tally* t[3] = {&c.median, &c.b, &c.crr15};
    for (int q = 0; q < 3; ++q) {
      pooled[q].merge(*t[q]);
      EXPECT_GE(t[q]->coverage(), 0.91) << q << " in the " << c.cell.packings << "-packing " << c.cell.censored << " cell";
      EXPECT_GT(t[q]->n, 200);  // the cells are not mostly skipped
    }
  }
  const char* names[3] = {"median", "b", "crr15"};
  for (int q = 0; q < 3; ++q) {
    RecordProperty(std::string("coverage_") + names[q], std::to_string(pooled[q].coverage()));
    EXPECT_GE(pooled[q].coverage(), 0.91) << names[q];
    EXPECT_LE(pooled[q].coverage(), 0.99) << names[q];
    EXPECT_LE(pooled[q].low_rate(), 0.04) << names[q];
    EXPECT_LE(pooled[q].high_rate(), 0.04) << names[q];
  }
}

}  // namespace
}  // namespace liq::stats
