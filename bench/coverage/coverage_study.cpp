// Coverage study of the censored intervals (issue 11, items 3-4): every interval through the
// production functions (stats/coverage.hpp). Prints, per cell and pooled, the 95% coverage of
// each condition's median N_L, of b and of CRR15, the tail misses and unbounded intervals; then
// a Weibull cell and the goodness-of-fit test's rejection rate there and in a log-normal cell;
// then the one-condition calibration (nu = d - 1 against n - 1). Exit code 0 when the pass
// criteria hold on the log-normal grid, 1 otherwise.
//   coverage_study [--draws K] [--seed S] [--band]   (--band: also the resistance curve's band, pointwise)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "stats/coverage.hpp"

int main(int argc, char** argv) {
  using namespace liq::stats;
  int draws = 4000;
  std::uint64_t seed = 20260311;
  bool band = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--draws") && i + 1 < argc)
      draws = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--band"))
      band = true;
    else {
      std::fprintf(stderr, "usage: %s [--draws K] [--seed S] [--band]\n", argv[0]);
      return 2;
    }
  }
  if (draws < 1) return 2;
  const auto t0 = std::chrono::steady_clock::now();
  CoverageDesign design;
  design.band = band;
  std::printf("design: CSR %.3g/%.3g/%.3g, b %.2f, CRR15 %.2f, tau %.2f, sigma %.2f (sd of ln N_L %.2f), %d draws per cell, seed %llu\n\n",
              design.csr[0], design.csr[1], design.csr[2], design.b, design.crr15, design.tau, design.sigma,
              std::hypot(design.tau, design.sigma), draws, static_cast<unsigned long long>(seed));

  std::vector<CellResult> grid;
  for (CoverageCell cell : coverage_grid()) {
    cell.gof = cell.packings == 12 && cell.censored == 0.25;  // the log-normal reference for the GOF test
    grid.push_back(run_coverage_cell(cell, draws, seed, design));
    std::fflush(stdout);
  }
  bool pass = false;
  std::printf("%s\n", coverage_report(grid, CoverageCriteria{}, pass).c_str());

  // A wrong distribution (reported, not a criterion): Weibull N_L across packings.
  const CellResult weibull = run_coverage_cell({12, 0.25, true, true}, draws, seed, design);
  bool unused = false;
  std::string w = coverage_report({weibull}, CoverageCriteria{}, unused);
  std::printf("%s", w.substr(0, w.find("pooled over")).c_str());
  for (const auto& c : grid)
    if (c.gof_tests > 0)
      std::printf("GOF (Anderson-Darling vs Kaplan-Meier, 499 bootstrap samples): rejects %.1f%% of log-normal conditions, %.1f%% of Weibull ones (12 packings, 25%% censored)\n\n",
                  100.0 * double(c.gof_rejections) / double(c.gof_tests),
                  100.0 * double(weibull.gof_rejections) / double(weibull.gof_tests));

  // The one-condition calibration behind nu = d - 1.
  std::printf("one condition, N(0,1) censored at a fixed limit: coverage with nu = d - 1 (used) | nu = n - 1\n");
  for (int n : {2, 3, 4, 6, 8, 12, 20, 50})
    for (double c : {0.1, 0.25, 0.5, 0.7}) {
      const ConditionCoverage r = one_condition_coverage(n, c, draws, seed);
      std::printf("  n %2d, %2.0f%% censored: %5.1f%% (low %4.1f%%, high %4.1f%%) | %5.1f%% (low %4.1f%%, high %4.1f%%)  [%ld without 2 events]\n",
                  n, 100 * c, 100 * r.events_df.coverage(), 100 * r.events_df.low_rate(), 100 * r.events_df.high_rate(),
                  100 * r.replicas_df.coverage(), 100 * r.replicas_df.low_rate(), 100 * r.replicas_df.high_rate(),
                  r.events_df.skipped);
    }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\nelapsed %.1f s; %s\n", s, pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}
