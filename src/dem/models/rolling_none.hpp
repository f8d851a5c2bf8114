#pragma once
// No rolling resistance: the PFC linear model transmits no moment (paper section 3.1).
// Rolling laws (e.g. PFC rrlinear) fill this slot; this one keeps no history and adds nothing.
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/lanes.hpp"
#include "dem/models/law_params.hpp"
#include "dem/pair_coefficients.hpp"

namespace liq::dem {

struct NoRolling {
  static constexpr Slot kSlot = Slot::rolling;
  static constexpr const char* kName = "none";
  static constexpr int history_size() { return 0; }
  static constexpr bool kActive = false;  // lets the contact loop skip the moment
  static std::vector<ParamInfo> parameters() { return {}; }
  explicit NoRolling(const LawParams&) {}
  NoRolling() = default;

  void fill(PairCoefficients& c) const { c.kr = 0; }
  template <class T>
  LIQ_INLINE RollingResult<T> compute(const ContactState<T>&, T*) const {
    return {zero3<T>(), splat<T>(0)};
  }
  template <class T>
  LIQ_INLINE static T energy(const Coeff<T>&, const T*) {
    return splat<T>(0);
  }
};

}  // namespace liq::dem
