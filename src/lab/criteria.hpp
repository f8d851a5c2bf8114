#pragma once
// Liquefaction criteria (DESIGN.md section 4) as the lab measures them, each recorded when first
// met, as a cycle count (fractional: phase / 2 pi) at the crossing: linear between the step
// before and the step that met it.
//   ru                ru = du/sigma'_3c >= threshold (0.95)
//   double_amplitude  peak-to-trough axial strain over any half cycle of the load >= 5%: the
//                     strain range since the load reversal before the last one (the current
//                     half cycle and the one before it), so a swing is seen as it happens, not
//                     in fixed phase windows
//   single_amplitude  |eps_a - eps_mean| >= 2.5%, about the mean strain of the last load cycle
//                     (the midpoint of its strain range between reversals; 0, the strain at the
//                     start of cycling, until one cycle has been loaded), so a drift of the mean
//                     is not counted as an amplitude
//   peak_strain       the largest |eps_a| since the start of cycling >= the configured value
//                     (2.5% default; the paper's "critical liquefaction strain" 2.1% as an
//                     option): the one-way wave's criterion, drift included
// The primary criterion decides N_L; "auto" takes peak_strain for a wave that never reverses
// (ru cannot reach 0.95 for frictional spheres under q > 0, DESIGN.md section 4) and the first
// of ru and double_amplitude for two-way waves. None met by the cycle limit: right-censored.
// Flow on first loading, not a cyclic count: the primary met, and some criterion (not only the
// primary) met before the load first reversed. A two-way wave's run-away to 2.5% before its
// first peak is flow although its primary (ru 0.95 or 5% double amplitude) comes after the peak.
#include <string>

#include "dem/state_archive.hpp"
#include "io/replica_spec.hpp"

namespace liq::lab {

struct CriterionState {
  double cycle = -1;  // when first met; -1 not met
  bool met() const { return cycle >= 0; }
};

class LiquefactionCriteria {
 public:
  LiquefactionCriteria(const io::CriteriaSpec& spec, bool wave_reverses);
  // Called every step: cycle (fractional), ru, axial strain since the start of cycling, and
  // whether the target load reversed (an extremum of q_target) at this step.
  void update(double cycle, double ru, double eps_a, bool load_reversal);
  bool primary_met() const { return primary_cycle() >= 0; }
  double primary_cycle() const;
  const std::string& primary() const { return primary_; }
  void checkpoint(dem::StateArchive& a);
  bool flow_first_load() const;

  CriterionState ru, double_amplitude, single_amplitude, peak_strain;
  double ru_peak = 0;   // largest ru seen
  double eps_peak = 0;  // largest |eps_a| since the start of cycling
  double da_peak = 0;   // largest double amplitude (half-cycle peak-to-trough)
  double sa_peak = 0;   // largest single amplitude about the cycle's mean

 private:
  struct Range {
    double lo = 0, hi = 0;
    void add(double e) { lo = std::min(lo, e), hi = std::max(hi, e); }
  };
  io::CriteriaSpec spec_;
  std::string primary_;
  double first_reversal_ = -1;
  int reversals_ = 0;
  Range previous_half_, current_half_;  // strain ranges of the last closed and the open half cycle
  double mean_ = 0;                     // midpoint of the last load cycle's strain range
  bool started_ = false;
  double cycle_prev_ = 0, ru_prev_ = 0, da_prev_ = 0, sa_prev_ = 0, peak_prev_ = 0;
};

}  // namespace liq::lab
