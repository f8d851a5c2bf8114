#include "dem/models/registry.hpp"

#include <cmath>
#include <sstream>

#include "dem/error.hpp"

namespace liq::dem {
namespace {
std::vector<LawEntry>& table() {
  static std::vector<LawEntry> laws;
  return laws;
}

std::string context(const LawEntry& law) {
  return std::string("contact model slot '") + slot_name(law.slot) + "', law '" + law.name + "'";
}

std::string format_range(const ParamInfo& p) {
  std::ostringstream s;
  s << "[" << p.min << ", " << p.max << "]" << (p.unit.empty() ? "" : " " + p.unit);
  return s.str();
}
}  // namespace

const char* slot_name(Slot s) {
  switch (s) {
    case Slot::normal: return "normal";
    case Slot::damping: return "damping";
    case Slot::tangential: return "tangential";
    case Slot::rolling: return "rolling";
  }
  return "?";
}

const std::vector<LawEntry>& registered_laws() { return table(); }

const LawEntry* find_law(Slot slot, const std::string& name) {
  for (const auto& e : table())
    if (e.slot == slot && e.name == name) return &e;
  return nullptr;
}

bool add_law(LawEntry entry) {
  if (find_law(entry.slot, entry.name))
    throw Error(std::string("law '") + entry.name + "' registered twice in slot " +
                slot_name(entry.slot));
  table().push_back(std::move(entry));
  return true;
}

LawParams resolve_params(const LawEntry& law, const LawParams& given) {
  LawParams out;
  for (const auto& [key, value] : given.values) {
    const ParamInfo* info = nullptr;
    for (const auto& p : law.params)
      if (p.key == key) info = &p;
    if (!info) {
      std::string valid;
      for (const auto& p : law.params) valid += (valid.empty() ? "" : ", ") + p.key;
      throw Error(context(law) + ": unknown parameter '" + key + "' (valid: " +
                  (valid.empty() ? "none" : valid) + ")");
    }
    if (!std::isfinite(value) || value < info->min || value > info->max) {
      std::ostringstream s;
      s << context(law) << ": parameter '" << key << "' = " << value << " is outside "
        << format_range(*info);
      throw Error(s.str());
    }
  }
  for (const auto& p : law.params) {
    auto it = given.values.find(p.key);
    if (it == given.values.end() && p.required)
      throw Error(context(law) + ": parameter '" + p.key + "' is required, range " +
                  format_range(p));
    out.values[p.key] = it != given.values.end() ? it->second : p.default_value;
  }
  for (const auto& [key, value] : given.options) {
    const OptionInfo* info = nullptr;
    for (const auto& o : law.options)
      if (o.key == key) info = &o;
    if (!info) throw Error(context(law) + ": unknown option '" + key + "'");
    bool ok = false;
    std::string valid;
    for (const auto& c : info->choices) {
      ok = ok || c == value;
      valid += (valid.empty() ? "" : ", ") + c;
    }
    if (!ok)
      throw Error(context(law) + ": option '" + key + "' = '" + value + "' is not one of: " +
                  valid);
  }
  for (const auto& o : law.options) {
    auto it = given.options.find(o.key);
    out.options[o.key] = it != given.options.end() ? it->second : o.choices.front();
  }
  return out;
}

namespace {
template <class Ptr>
Ptr make_slot(Slot slot, const LawSpec& spec) {
  const LawEntry* law = find_law(slot, spec.name);
  if (!law) {
    std::string valid;
    for (const auto& e : table())
      if (e.slot == slot) valid += (valid.empty() ? "" : ", ") + e.name;
    throw Error(std::string("contact model slot '") + slot_name(slot) + "': unknown law '" +
                spec.name + "' (registered: " + valid + ")");
  }
  return std::get<Ptr>(law->make(resolve_params(*law, spec.params)));
}
}  // namespace

ContactModel make_contact_model(const ContactModelSpec& spec) {
  ContactModel m;
  m.normal = make_slot<std::shared_ptr<const NormalSlotLaw>>(Slot::normal, spec.normal);
  m.damping = make_slot<std::shared_ptr<const DampingSlotLaw>>(Slot::damping, spec.damping);
  m.tangential =
      make_slot<std::shared_ptr<const TangentialSlotLaw>>(Slot::tangential, spec.tangential);
  m.rolling = make_slot<std::shared_ptr<const RollingSlotLaw>>(Slot::rolling, spec.rolling);
  const auto kappa = spec.tangential.params.values.find("kappa");
  if (kappa != spec.tangential.params.values.end() && kappa->second > 0 &&
      !find_law(Slot::normal, spec.normal.name)->constant_stiffness)
    throw Error("tangential law '" + spec.tangential.name + "': kappa sets ks = kn/kappa from a " +
                "constant normal stiffness, which normal law '" + spec.normal.name +
                "' does not have; give ks (N/m) or use tangential law 'mindlin'");
  if (find_law(Slot::rolling, spec.rolling.name)->needs_constant_shear &&
      !find_law(Slot::tangential, spec.tangential.name)->constant_stiffness)
    throw Error("rolling law '" + spec.rolling.name + "' derives its stiffness from a constant " +
                "shear stiffness (kr = ks*Rbar^2), which tangential law '" +
                spec.tangential.name + "' does not have; use tangential law 'coulomb'");
  m.description = spec.normal.name + "+" + spec.damping.name + "+" + spec.tangential.name + "+" +
                  spec.rolling.name;
  return m;
}

}  // namespace liq::dem
