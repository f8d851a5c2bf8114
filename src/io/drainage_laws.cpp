#include "io/drainage_laws.hpp"

#include <stdexcept>

namespace liq::io {
namespace {
std::vector<DrainageDeclaration>& table() {
  static std::vector<DrainageDeclaration> laws;
  return laws;
}
}  // namespace

const std::vector<DrainageDeclaration>& drainage_laws() { return table(); }

const DrainageDeclaration* find_drainage_law(const std::string& name) {
  for (const auto& d : table())
    if (d.name == name) return &d;
  return nullptr;
}

bool declare_drainage_law(DrainageDeclaration d) {
  if (find_drainage_law(d.name)) throw std::logic_error("drainage law '" + d.name + "' declared twice");
  table().push_back(std::move(d));
  return true;
}

}  // namespace liq::io
