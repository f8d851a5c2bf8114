#pragma once
// Coverage study of the censored intervals (issue 11): simulated virtual triaxial campaigns,
// J packings each tested at every CSR level (common random numbers):
//   ln N_ij = alpha + beta ln CSR_i + u_j + e_ij,  u_j ~ N(0, tau^2),  e_ij ~ N(0, sigma^2),
// right-censored at a cycle limit set for a target overall censored fraction. Every draw goes
// through the production functions: median_life per condition (CSR level; the summary's own
// estimator, so every condition counts, whichever interval it gets),
// fit_mixed_resistance_curve for b and CRR15, lognormal_gof where asked. A Weibull cell swaps
// the normal packing effect for a log-Weibull one (N_L Weibull across packings, shape
// pi / (tau sqrt 6)) with the same sd, to show what a wrong distribution does. The truths: each
// condition's marginal median N_L, exp(alpha + beta ln CSR + median(u + e)) (the median offset
// is 0 in the normal cells), b, and CRR15 = the CSR whose marginal median N_L is 15.
// Shared by bench/coverage/coverage_study.cpp and tests/unit/coverage_test.cpp.
#include <cstdint>
#include <string>
#include <vector>

namespace liq::stats {

struct CoverageDesign {
  std::vector<double> csr = {0.10, 0.13, 0.17};
  double b = 0.3;       // CSR = a N^-b: beta = -1/b
  double crr15 = 0.13;  // CSR at median N_L = 15
  double tau = 1.2;     // packing sd of ln N_L
  double sigma = 0.6;   // within-packing sd
  double level = 0.95;
  bool band = false;    // also tally the curve's band pointwise (MixedCurve::band; slow)
};

struct CoverageCell {
  int packings = 8;
  double censored = 0.25;  // target overall censored fraction
  bool weibull = false;
  bool gof = false;        // run the goodness-of-fit test on every condition
};

// Misses by side: `low` = the truth lies below the interval, `high` = above it.
struct Tally {
  long n = 0, covered = 0, low = 0, high = 0, unbounded = 0, skipped = 0;
  void add(double truth, double lo, double hi);
  void merge(const Tally& o);
  double coverage() const { return n ? double(covered) / double(n) : 0; }
  double low_rate() const { return n ? double(low) / double(n) : 0; }
  double high_rate() const { return n ? double(high) / double(n) : 0; }
};

struct CellResult {
  CoverageCell cell;
  double cycle_limit = 0, censored = 0;  // the limit used and the censored fraction seen
  Tally median, b, crr15;                // median: every condition, through stats::median_life
  Tally band;                            // each band point of each fit (with CoverageDesign::band)
  Tally median_fit, median_order;        // median split by method: log-normal fit | order statistics
  long gof_tests = 0, gof_rejections = 0;  // at the 5% level
  double seconds = 0;
};

// The 3 x 3 grid of issue 11: 4, 8, 12 packings x 0, 25, 50% censored.
std::vector<CoverageCell> coverage_grid();
// `draws` simulated campaigns; the seed of draw k is a hash of (seed, cell, k).
CellResult run_coverage_cell(const CoverageCell& cell, int draws, std::uint64_t seed,
                             const CoverageDesign& design = {});

// One condition alone (the calibration of stats/censored_lognormal.hpp): n replicas of
// N(0, 1) right-censored at the (1 - censored) quantile, the profile interval with nu = d - 1
// (production) and with nu = n - 1 (the alternative). Samples without 2 liquefied are skipped.
struct ConditionCoverage {
  int n = 0;
  double censored = 0;
  Tally events_df, replicas_df;
};
ConditionCoverage one_condition_coverage(int n, double censored, int draws, std::uint64_t seed);

struct CoverageCriteria {
  double pooled_lo = 0.93, pooled_hi = 0.97, cell_min = 0.91, tail_max = 0.035, cell_tail_max = 0.035;
};
// The report table; `pass` is set from the criteria on the log-normal cells: pooled per
// quantity, coverage within [pooled_lo, pooled_hi]; in every cell, coverage >= cell_min and
// each tail <= cell_tail_max; pooled tails <= tail_max. The median's split by method is reported,
// not judged. Weibull cells are reported only.
std::string coverage_report(const std::vector<CellResult>& cells, const CoverageCriteria& criteria, bool& pass);

}  // namespace liq::stats
