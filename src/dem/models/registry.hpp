#pragma once
// One registry maps configuration names to contact laws, per slot. A law registers itself from
// its own .cpp file (`register_law<Law>()`), so adding a law is new files only; its declared
// parameters (unit, range, default) drive validation here and in the io layer.
#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/models/erased.hpp"
#include "dem/models/law_params.hpp"

namespace liq::dem {

const char* slot_name(Slot s);

using SlotLawPtr = std::variant<std::shared_ptr<const NormalSlotLaw>,
                                std::shared_ptr<const DampingSlotLaw>,
                                std::shared_ptr<const TangentialSlotLaw>,
                                std::shared_ptr<const RollingSlotLaw>>;

struct LawEntry {
  Slot slot;
  std::string name;
  std::vector<ParamInfo> params;
  std::vector<OptionInfo> options;
  std::function<SlotLawPtr(const LawParams&)> make;
  bool constant_stiffness = false;  // its stiffness is a pair constant (not overlap-dependent)
  bool needs_constant_shear = false;  // it derives a constant from the shear stiffness
  bool reads_clock = false;  // it reads the physical clock (its result depends on the lab's rate)
};

// All registered laws (every slot), in registration order.
const std::vector<LawEntry>& registered_laws();
const LawEntry* find_law(Slot slot, const std::string& name);
bool add_law(LawEntry entry);

// Checks names, ranges and options against the law's declaration and fills defaults;
// throws dem::Error naming the slot, law, key and valid range.
LawParams resolve_params(const LawEntry& law, const LawParams& given);

struct LawSpec {
  std::string name;
  LawParams params;
};
struct ContactModelSpec {
  LawSpec normal{"linear", {}};
  LawSpec damping{"viscous", {}};
  LawSpec tangential{"coulomb", {}};
  LawSpec rolling{"none", {}};
};
ContactModel make_contact_model(const ContactModelSpec& spec);

template <class Law>
bool register_law() {
  LawEntry e;
  e.slot = Law::kSlot;
  e.name = Law::kName;
  e.params = Law::parameters();
  if constexpr (requires { Law::options(); }) e.options = Law::options();
  if constexpr (requires { Law::kConstantStiffness; }) e.constant_stiffness = Law::kConstantStiffness;
  if constexpr (requires { Law::kNeedsConstantShear; }) e.needs_constant_shear = Law::kNeedsConstantShear;
  if constexpr (requires { Law::kReadsPhysicalClock; }) e.reads_clock = Law::kReadsPhysicalClock;
  e.make = [](const LawParams& p) -> SlotLawPtr { return make_erased(Law(p)); };
  return add_law(std::move(e));
}

}  // namespace liq::dem
