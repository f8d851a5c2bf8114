#pragma once
// The cyclic resistance curve CSR = a * N_L^-b fitted as a censored log-normal regression of
// ln N_L on ln CSR (DESIGN.md section 5): ln N_L = alpha + beta ln CSR + sigma eps, so
// b = -1/beta, a = exp(-alpha/beta), CRR15 = exp((ln 15 - alpha)/beta). Intervals are Wald
// intervals through the delta method on the MLE's covariance.
#include <vector>

#include "stats/intervals.hpp"

namespace liq::stats {

struct ResistanceCurve {
  bool ok = false;
  Interval a, b, crr15;
  double sigma = 0;           // scatter of ln N_L about the curve
  bool crr15_extrapolated = false;  // N = 15 outside the group's range of N_L
  int levels = 0;             // distinct CSR levels
};

ResistanceCurve fit_resistance_curve(const std::vector<double>& csr, const std::vector<double>& N,
                                     const std::vector<bool>& censored, double level = 0.95);

}  // namespace liq::stats
