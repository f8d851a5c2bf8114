#pragma once
// The table a user reads first, from a study file: condition, n, liquefied, censored, failed,
// N_L geometric mean (or median) [95% CI], peak ru, CRR15 [CI] and b [CI] of its curve.
#include <string>

namespace liq::cli {

// Text (aligned columns) or CSV; throws on a file that is not a study file.
std::string summary_table(const std::string& study_file, bool csv);

}  // namespace liq::cli
