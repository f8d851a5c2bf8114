#include "lab/criteria.hpp"

#include <algorithm>
#include <cmath>

namespace liq::lab {

LiquefactionCriteria::LiquefactionCriteria(const io::CriteriaSpec& spec, bool wave_reverses)
    : spec_(spec), primary_(spec.primary) {
  if (primary_ == "auto") primary_ = wave_reverses ? "ru_or_double_amplitude" : "peak_strain";
}

void LiquefactionCriteria::update(double cycle, double r, double eps_a) {
  const long k = long(std::floor(cycle));
  if (k != cycle_index_) {
    cycle_index_ = k;
    cycle_min_ = cycle_max_ = eps_a;
  }
  cycle_min_ = std::min(cycle_min_, eps_a);
  cycle_max_ = std::max(cycle_max_, eps_a);
  ru_peak = std::max(ru_peak, r);
  eps_peak = std::max(eps_peak, std::abs(eps_a));
  da_peak = std::max(da_peak, cycle_max_ - cycle_min_);
  if (!ru.met() && r >= spec_.ru) ru.cycle = cycle;
  if (!double_amplitude.met() && cycle_max_ - cycle_min_ >= spec_.double_amplitude)
    double_amplitude.cycle = cycle;
  if (!single_amplitude.met() && std::abs(eps_a) >= spec_.single_amplitude)
    single_amplitude.cycle = cycle;
  if (!peak_strain.met() && eps_peak >= spec_.peak_strain) peak_strain.cycle = cycle;
}

double LiquefactionCriteria::primary_cycle() const {
  if (primary_ == "ru") return ru.cycle;
  if (primary_ == "double_amplitude") return double_amplitude.cycle;
  if (primary_ == "single_amplitude") return single_amplitude.cycle;
  if (primary_ == "peak_strain") return peak_strain.cycle;
  // ru_or_double_amplitude: the first met
  if (ru.met() && double_amplitude.met()) return std::min(ru.cycle, double_amplitude.cycle);
  return ru.met() ? ru.cycle : double_amplitude.cycle;
}

}  // namespace liq::lab
