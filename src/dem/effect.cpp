#include "dem/effect.hpp"

#include "dem/error.hpp"
#include "dem/models/registry.hpp"

namespace liq::dem {
namespace {
std::vector<EffectEntry>& table() {
  static std::vector<EffectEntry> effects;
  return effects;
}
}  // namespace

const std::vector<EffectEntry>& registered_effects() { return table(); }

const EffectEntry* find_effect(const std::string& name) {
  for (const auto& e : table())
    if (e.name == name) return &e;
  return nullptr;
}

bool add_effect(EffectEntry entry) {
  if (find_effect(entry.name)) throw Error("effect '" + entry.name + "' registered twice");
  table().push_back(std::move(entry));
  return true;
}

std::unique_ptr<Effect> make_effect(const std::string& name, const LawParams& params) {
  const EffectEntry* e = find_effect(name);
  if (!e) {
    std::string valid;
    for (const auto& x : table()) valid += (valid.empty() ? "" : ", ") + x.name;
    throw Error("unknown effect '" + name + "' (registered: " + valid + ")");
  }
  // Same validation as a contact law: reuse the law checker with an effect-shaped entry.
  LawEntry as_law{Slot::normal, "effect " + name, e->params, {}, {}};
  return e->make(resolve_params(as_law, params));
}

}  // namespace liq::dem
