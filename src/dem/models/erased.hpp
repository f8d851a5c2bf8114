#pragma once
// Adapters from a concrete law (a value type with template compute functions) to the slot
// interfaces of contact_model.hpp, instantiated for one contact (double). The contact loop
// recognises these adapters and calls the concrete law directly, in lanes.
#include <memory>
#include <type_traits>

#include "dem/contact_model.hpp"
#include "dem/models/law_params.hpp"

namespace liq::dem {

template <class Law>
struct ErasedNormal final : NormalSlotLaw {
  Law law;
  explicit ErasedNormal(const Law& l) : law(l) {}
  void fill(PairCoefficients& c) const override { law.fill(c); }
  double force(const ContactState<double>& s) const override { return law.force(s); }
  double tangent_stiffness(const Coeff<double>& c, double d) const override {
    return law.tangent_stiffness(c, d);
  }
  double energy(const Coeff<double>& c, double d) const override { return law.energy(c, d); }
};

template <class Law>
struct ErasedDamping final : DampingSlotLaw {
  Law law;
  explicit ErasedDamping(const Law& l) : law(l) {}
  void fill(PairCoefficients& c) const override { law.fill(c); }
  bool normal_dashpot() const override { return law.normal_dashpot(); }
  bool shear_dashpot() const override { return law.shear_dashpot(); }
  double normal(const ContactState<double>& s) const override { return law.normal(s); }
  double clip(double fn) const override { return law.clip(fn); }
  V3<double> shear(const ContactState<double>& s) const override { return law.shear(s); }
};

template <class Law>
struct ErasedTangential final : TangentialSlotLaw {
  Law law;
  explicit ErasedTangential(const Law& l) : law(l) {}
  int history_size() const override { return law.history_size(); }
  void fill(PairCoefficients& c) const override { law.fill(c); }
  TangentialResult<double> compute(const ContactState<double>& s, double* h) const override {
    return law.compute(s, h);
  }
  double tangent_stiffness(const Coeff<double>& c, double d) const override {
    return law.tangent_stiffness(c, d);
  }
  double energy(const Coeff<double>& c, double d, const double* h) const override {
    return law.energy(c, d, h);
  }
  V3<double> shear_force(const double* h) const override { return Law::shear_force(h); }
};

template <class Law>
struct ErasedRolling final : RollingSlotLaw {
  Law law;
  explicit ErasedRolling(const Law& l) : law(l) {}
  int history_size() const override { return law.history_size(); }
  void fill(PairCoefficients& c) const override { law.fill(c); }
  RollingResult<double> compute(const ContactState<double>& s, double* h) const override {
    return law.compute(s, h);
  }
  double energy(const Coeff<double>& c, const double* h) const override {
    return law.energy(c, h);
  }
};

template <class Law>
auto make_erased(const Law& law) {
  if constexpr (Law::kSlot == Slot::normal)
    return std::shared_ptr<const NormalSlotLaw>(std::make_shared<const ErasedNormal<Law>>(law));
  else if constexpr (Law::kSlot == Slot::damping)
    return std::shared_ptr<const DampingSlotLaw>(std::make_shared<const ErasedDamping<Law>>(law));
  else if constexpr (Law::kSlot == Slot::tangential)
    return std::shared_ptr<const TangentialSlotLaw>(
        std::make_shared<const ErasedTangential<Law>>(law));
  else
    return std::shared_ptr<const RollingSlotLaw>(std::make_shared<const ErasedRolling<Law>>(law));
}

}  // namespace liq::dem

namespace liq::dem {

// The adapter type of a law in its slot, and the law behind an interface pointer when it is
// that adapter (the contact loop's way to reach a compiled law).
template <class Law>
using ErasedOf = std::conditional_t<
    Law::kSlot == Slot::normal, ErasedNormal<Law>,
    std::conditional_t<Law::kSlot == Slot::damping, ErasedDamping<Law>,
                       std::conditional_t<Law::kSlot == Slot::tangential, ErasedTangential<Law>,
                                          ErasedRolling<Law>>>>;
template <class Law, class Base>
const Law* compiled_law(const Base* slot) {
  const auto* e = dynamic_cast<const ErasedOf<Law>*>(slot);
  return e ? &e->law : nullptr;
}

}  // namespace liq::dem
