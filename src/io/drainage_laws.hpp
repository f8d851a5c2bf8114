#pragma once
// The drainage laws a replica config may name under `drainage:`, as declarations (name,
// parameters with units, ranges and priors, whether the law reads the physical clock). The lab
// defines each law (src/lab/drainage_*.cpp) and declares it here from its own file, so that the
// config reader validates the keys without knowing the physics.
#include <string>
#include <vector>

#include "dem/models/law_params.hpp"

namespace liq::io {

struct DrainageDeclaration {
  std::string name;
  std::vector<dem::ParamInfo> params;
  bool reads_clock = false;
  std::string doc;
};

const std::vector<DrainageDeclaration>& drainage_laws();
const DrainageDeclaration* find_drainage_law(const std::string& name);
bool declare_drainage_law(DrainageDeclaration d);

}  // namespace liq::io
