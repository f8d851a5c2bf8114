#include "lab/drainage.hpp"

#include <map>
#include <stdexcept>

namespace liq::lab {
namespace {
std::map<std::string, DrainageMaker>& makers() {
  static std::map<std::string, DrainageMaker> m;
  return m;
}
}  // namespace

bool register_drainage(io::DrainageDeclaration declaration, DrainageMaker make) {
  makers()[declaration.name] = std::move(make);
  return io::declare_drainage_law(std::move(declaration));
}

std::unique_ptr<DrainageLaw> make_drainage(const io::DrainageSpec& spec) {
  const auto it = makers().find(spec.law);
  if (it == makers().end()) throw std::runtime_error("unknown drainage law '" + spec.law + "'");
  return it->second(spec.params);
}

}  // namespace liq::lab
