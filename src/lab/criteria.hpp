#pragma once
// Liquefaction criteria (DESIGN.md section 4), each recorded when first met, as a cycle count
// (fractional: phase / 2 pi):
//   ru           ru = du/sigma'_3c >= threshold (0.95)
//   double_amplitude   peak-to-peak axial strain within one cycle >= 5%
//   single_amplitude   |axial strain since the start of cycling| >= 2.5%
//   peak_strain  the largest axial strain since the start of cycling >= the configured value
//                (2.5% default; the paper's "critical liquefaction strain" 2.1% as an option)
// The primary criterion decides N_L; "auto" takes peak_strain for a wave that never reverses
// (ru cannot reach 0.95 for frictional spheres under q > 0, DESIGN.md section 4) and the first
// of ru and double_amplitude for two-way waves. None met by the cycle limit: right-censored.
#include <string>

#include "io/replica_spec.hpp"

namespace liq::lab {

struct CriterionState {
  double cycle = -1;  // when first met; -1 not met
  bool met() const { return cycle >= 0; }
};

class LiquefactionCriteria {
 public:
  LiquefactionCriteria(const io::CriteriaSpec& spec, bool wave_reverses);
  // Called every step: cycle (fractional), ru, axial strain since the start of cycling.
  void update(double cycle, double ru, double eps_a);
  bool primary_met() const { return primary_cycle() >= 0; }
  double primary_cycle() const;
  const std::string& primary() const { return primary_; }

  CriterionState ru, double_amplitude, single_amplitude, peak_strain;
  double ru_peak = 0;        // largest ru seen
  double eps_peak = 0;       // largest |eps_a| since the start of cycling
  double da_peak = 0;        // largest peak-to-peak strain within one cycle

 private:
  io::CriteriaSpec spec_;
  std::string primary_;
  long cycle_index_ = -1;
  double cycle_min_ = 0, cycle_max_ = 0;
};

}  // namespace liq::lab
