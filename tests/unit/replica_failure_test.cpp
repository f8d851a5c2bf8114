// A replica whose numbers go non-finite (issue 3, acceptance 11) stops with a clear error and a
// result marked failed: not a crash, not a fake outcome, and its file says so.
// The failure is real, not mocked: this file registers a normal law whose force turns NaN once
// an overlap exceeds 0.3% of the particle radius, which happens during consolidation.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "dem/models/normal_linear.hpp"
#include "dem/models/registry.hpp"
#include "lab/replica_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

struct BrokenLinear : dem::LinearNormal {
  static constexpr const char* kName = "test_nan_beyond_overlap";
  using dem::LinearNormal::LinearNormal;
  template <class T>
  static T force(const dem::ContactState<T>& s) {
    if constexpr (std::is_same_v<T, double>) {
      return s.overlap > 0.003 * 1.25e-3 ? std::numeric_limits<double>::quiet_NaN()
                                         : s.c.kn * s.overlap;
    } else {
      return s.c.kn * s.overlap;  // the lane path never sees an unknown law
    }
  }
};
const bool registered = dem::register_law<BrokenLinear>();

TEST(ReplicaFailure, NonFiniteStateGivesAFailedResult) {
  ASSERT_TRUE(registered);
  auto spec = quick_spec({"specimen.particles=200"});
  spec.material.contact.normal.name = "test_nan_beyond_overlap";
  lab::ReplicaResult res;
  ASSERT_NO_THROW(res = run_quiet(spec));
  EXPECT_EQ(res.status, "failed");
  EXPECT_NE(res.reason.find("non-finite"), std::string::npos) << res.reason;
  std::printf("failure reason: %s\n", res.reason.c_str());
  EXPECT_FALSE(res.liquefied);
  EXPECT_FALSE(res.censored);
  EXPECT_EQ(res.N_L, 0);

  const std::string file = std::string(LIQ_BINARY_DIR) + "/test-failed-replica.h5";
  lab::write_replica_file(file, spec, res);
  const auto back = lab::read_replica_file(file);
  EXPECT_EQ(back.status, "failed");
  EXPECT_EQ(back.reason, res.reason);
  EXPECT_FALSE(back.liquefied || back.censored);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace liq::test
