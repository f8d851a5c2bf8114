// Consolidation of the periodic cell (issue 3, acceptance 2): see consolidation_check.hpp.
#include "support/consolidation_check.hpp"

namespace liq::test {
namespace {

TEST(Consolidation, PeriodicReachesStressAndDensity) { check_seeds("quick_uncalibrated.yaml", {}); }

}  // namespace
}  // namespace liq::test
