#include "lab/criteria.hpp"

#include <algorithm>
#include <cmath>

namespace liq::lab {
namespace {

// The cycle at which `value` crossed `threshold` between the previous step and this one.
double crossing(double c0, double v0, double c1, double v1, double threshold) {
  if (!(v1 > v0)) return c1;
  return std::clamp(c0 + (threshold - v0) / (v1 - v0) * (c1 - c0), c0, c1);
}

void meet(CriterionState& s, double c0, double v0, double c1, double v1, double threshold) {
  if (!s.met() && v1 >= threshold) s.cycle = crossing(c0, v0, c1, v1, threshold);
}

}  // namespace

LiquefactionCriteria::LiquefactionCriteria(const io::CriteriaSpec& spec, bool wave_reverses)
    : spec_(spec), primary_(spec.primary) {
  if (primary_ == "auto") primary_ = wave_reverses ? "ru_or_double_amplitude" : "peak_strain";
}

void LiquefactionCriteria::update(double cycle, double r, double eps_a, bool load_reversal) {
  if (load_reversal) {
    if (first_reversal_ < 0) first_reversal_ = cycle;
    // The closed half cycle and the one before it make the last load cycle: its midpoint is the
    // mean strain that single amplitude is measured about.
    if (++reversals_ >= 2)
      mean_ = 0.5 * (std::max(previous_half_.hi, current_half_.hi) + std::min(previous_half_.lo, current_half_.lo));
    previous_half_ = current_half_;
    current_half_ = {eps_a, eps_a};
  }
  current_half_.add(eps_a);
  if (reversals_ == 0) previous_half_ = current_half_;  // the first half cycle starts at eps_a = 0
  const double da = std::max(previous_half_.hi, current_half_.hi) - std::min(previous_half_.lo, current_half_.lo);
  const double sa = std::abs(eps_a - mean_);
  const double peak = std::max(eps_peak, std::abs(eps_a));
  if (!started_) {  // the first state has no step before it: a criterion met here is met now
    started_ = true;
    cycle_prev_ = cycle, ru_prev_ = r, da_prev_ = da, sa_prev_ = sa, peak_prev_ = peak;
  }
  meet(ru, cycle_prev_, ru_prev_, cycle, r, spec_.ru);
  meet(double_amplitude, cycle_prev_, da_prev_, cycle, da, spec_.double_amplitude);
  meet(single_amplitude, cycle_prev_, sa_prev_, cycle, sa, spec_.single_amplitude);
  meet(peak_strain, cycle_prev_, peak_prev_, cycle, peak, spec_.peak_strain);
  ru_peak = std::max(ru_peak, r);
  eps_peak = peak;
  da_peak = std::max(da_peak, da);
  sa_peak = std::max(sa_peak, sa);
  cycle_prev_ = cycle, ru_prev_ = r, da_prev_ = da, sa_prev_ = sa, peak_prev_ = peak;
}

bool LiquefactionCriteria::flow_first_load() const {
  if (!primary_met()) return false;
  double first = primary_cycle();
  for (const CriterionState* c : {&ru, &double_amplitude, &single_amplitude, &peak_strain})
    if (c->met()) first = std::min(first, c->cycle);
  return !(first_reversal_ >= 0 && first_reversal_ <= first);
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

void LiquefactionCriteria::checkpoint(dem::StateArchive& a) {
  const dem::StateArchive::Scope scope(a, "criteria");
  for (auto [name, c] : {std::pair{"ru", &ru}, {"double_amplitude", &double_amplitude},
                         {"single_amplitude", &single_amplitude}, {"peak_strain", &peak_strain}})
    a.value(name, c->cycle);
  for (auto [name, x] : {std::pair{"ru_peak", &ru_peak}, {"eps_peak", &eps_peak}, {"da_peak", &da_peak},
                         {"sa_peak", &sa_peak}, {"first_reversal", &first_reversal_}, {"mean", &mean_},
                         {"cycle_prev", &cycle_prev_}, {"ru_prev", &ru_prev_}, {"da_prev", &da_prev_},
                         {"sa_prev", &sa_prev_}, {"peak_prev", &peak_prev_}})
    a.value(name, *x);
  a.value("reversals", reversals_);
  a.value("previous_half", previous_half_);
  a.value("current_half", current_half_);
  a.value("started", started_);
}

}  // namespace liq::lab
