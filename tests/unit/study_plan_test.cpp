// Seeds, ids and sampling designs of a study plan (DESIGN.md section 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "ensemble/identity.hpp"
#include "ensemble/plan.hpp"
#include "ensemble/sampling.hpp"
#include "io/config_reader.hpp"
#include "io/study_spec.hpp"
#include "support/lab_fixtures.hpp"

namespace liq {
namespace {

ensemble::StudyPlan plan_of(const std::string& body) {
  const auto p = std::filesystem::path(LIQ_BINARY_DIR) / "study_plan.yaml";
  std::ofstream(p) << "name: plan\nseed: 3\nbase: " << test::config_path("quick_uncalibrated.yaml") << "\n" << body;
  return ensemble::make_plan(io::read_study_spec(p.string()));
}

TEST(StudyPlan, GridOrderSeedsAndIds) {
  const auto plan = plan_of(
      "packings: 2\nfactors:\n  loading.amplitude: [30.0e3, 40.0e3]\n  loading.frequency: [0.5, 1.0]\n"
      "  specimen.particles: [600, 800]\n");
  ASSERT_EQ(plan.conditions.size(), 8u);
  ASSERT_EQ(plan.tasks.size(), 16u);
  // Last factor fastest.
  EXPECT_EQ(plan.conditions[0].values[2].second, "600");
  EXPECT_EQ(plan.conditions[1].values[2].second, "800");
  EXPECT_EQ(plan.conditions[2].values[1].second, "1.0");
  EXPECT_EQ(plan.conditions[4].values[0].second, "40.0e3");
  std::set<std::string> ids;
  for (const auto& t : plan.tasks) ids.insert(t.id);
  // Frequencies resolve to the same replica: 2 amplitudes x 2 sizes x 2 packings distinct.
  EXPECT_EQ(ids.size(), 8u);
  EXPECT_EQ(plan.task(0, 0).id, plan.task(2, 0).id) << "0.5 Hz and 1 Hz: one computation";
  // A packing's seed ignores the loading but not the particle count.
  EXPECT_EQ(plan.task(0, 1).seed, plan.task(4, 1).seed);
  EXPECT_NE(plan.task(0, 1).seed, plan.task(1, 1).seed);
  EXPECT_NE(plan.task(0, 0).seed, plan.task(0, 1).seed);
  EXPECT_NE(plan.task(0, 0).id, plan.task(4, 0).id) << "amplitude enters the id";
}

// The fixed-friction preparation is the descent's first compression, so a study comparing the
// two shares the clouds (paired packings); the radius expansion draws its own.
TEST(StudyPlan, FixedFrictionAndTheDescentShareTheirPackings) {
  const auto plan = plan_of(
      "packings: 2\nfactors:\n  specimen.preparation: [friction_descent, fixed_friction, radius_expansion]\n");
  ASSERT_EQ(plan.conditions.size(), 3u);
  for (long k : {0, 1}) {
    EXPECT_EQ(plan.task(0, k).seed, plan.task(1, k).seed) << "packing " << k;
    EXPECT_NE(plan.task(0, k).seed, plan.task(2, k).seed) << "packing " << k;
    EXPECT_NE(plan.task(0, k).id, plan.task(1, k).id) << "two preparations, two replicas";
  }
}

// The loading's physical rate enters the id exactly when a part reads the physical clock.
TEST(StudyPlan, FrequencyEntersTheIdWhenAPartReadsTheClock) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(LIQ_BINARY_DIR) / "clock_id";
  fs::create_directories(dir / "materials");
  std::ifstream in(test::config_path("materials/silty_sand_modulus.yaml"));
  std::string mat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "  tangential: {law: coulomb, kappa: 1.0, mu: 0.5}";
  ASSERT_NE(mat.find(from), std::string::npos);
  for (const char* c : {"quick_uncalibrated.yaml", "monotonic_cu.yaml"})
    fs::copy_file(test::config_path(c), dir / c, fs::copy_options::overwrite_existing);
  auto ids = [&](const std::string& tangential, const std::string& test,
                 const std::string& appended = "") {
    std::string m = mat;
    m.replace(m.find(from), from.size(), tangential);
    m += appended;
    std::ofstream(dir / "materials" / "silty_sand_modulus.yaml") << m;
    std::vector<std::string> out;
    const bool cyclic = test == std::string("cyclic");
    for (const char* f : {"0.5", "1.0", "2.5"}) {
      const std::string set = cyclic ? std::string("loading.frequency=") + f
                                     : std::string("loading.strain_rate=") + f + "e-4";
      const fs::path config = dir / (cyclic ? "quick_uncalibrated.yaml" : "monotonic_cu.yaml");
      out.push_back(ensemble::replica_id(io::read_replica_spec(config.string(), {set})));
    }
    return out;
  };
  for (const char* test : {"cyclic", "monotonic"}) {
    const auto off = ids(from, test);
    EXPECT_EQ(off[0], off[1]) << test;
    EXPECT_EQ(off[1], off[2]) << test;
    const auto on = ids("  tangential: {law: rate_friction, kappa: 1.0, mu: 0.5, a: 0.01}", test);
    EXPECT_NE(on[0], on[1]) << test;
    EXPECT_NE(on[1], on[2]) << test;
    EXPECT_NE(on[0], on[2]) << test;
    const auto drag = ids(from, test, "\neffects: [{effect: fluid_drag, eta: 1.0e-3}]\n");
    EXPECT_NE(drag[0], drag[1]) << test;
    EXPECT_NE(drag[1], drag[2]) << test;
    EXPECT_NE(drag[0], off[0]) << test << ": the effect enters the id";
  }
}

TEST(StudyPlan, ACommonLawWhoseParameterIsAFactorPlans) {
  // rrlinear needs mu_r: set for every replica, its mu_r a factor. The common keys alone are
  // not a whole config, with a level they are.
  const auto plan = plan_of(
      "packings: 1\nset:\n  material.contact.rolling.law: rrlinear\nfactors:\n"
      "  material.contact.rolling.mu_r: [0.03, 0.06]\n  loading.amplitude: [30.0e3, 40.0e3]\n");
  ASSERT_EQ(plan.conditions.size(), 4u);
  EXPECT_EQ(plan.task(0, 0).spec.material.contact.rolling.name, "rrlinear");
  EXPECT_EQ(plan.task(0, 0).spec.material.contact.rolling.params.values.at("mu_r"), 0.03);
  EXPECT_EQ(plan.task(3, 0).spec.material.contact.rolling.params.values.at("mu_r"), 0.06);
  EXPECT_EQ(plan.task(3, 0).spec.loading.amplitude, 40.0e3);
  // Without the factor the common law is still refused, naming 'set' and the parameter.
  try {
    plan_of("packings: 1\nset:\n  material.contact.rolling.law: rrlinear\nfactors:\n  loading.amplitude: [30.0e3]\n");
    ADD_FAILURE() << "a rolling law without its mu_r planned";
  } catch (const io::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("key 'set'"), std::string::npos) << m;
    EXPECT_NE(m.find("'mu_r' is required"), std::string::npos) << m;
  }
  // A bad level is still named as that level, not as the common keys.
  try {
    plan_of("packings: 1\nset:\n  material.contact.rolling.law: rrlinear\nfactors:\n"
            "  material.contact.rolling.mu_r: [0.03, -1]\n");
    ADD_FAILURE() << "mu_r -1 planned";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("level '-1'"), std::string::npos) << e.what();
  }
}

TEST(StudyPlan, ListedConditionsKeepBaseValues) {
  const auto plan = plan_of(
      "conditions:\n  - {loading.amplitude: 20.0e3}\n  - {loading.amplitude: 20.0e3, specimen.relative_density: 0.6}\n");
  ASSERT_EQ(plan.conditions.size(), 2u);
  EXPECT_EQ(plan.conditions[0].values[1].second, "-");
  EXPECT_DOUBLE_EQ(plan.conditions[0].Dr, 0.4);  // quick_uncalibrated.yaml's own value
  EXPECT_DOUBLE_EQ(plan.conditions[1].Dr, 0.6);
  // The density target is not a generation input: both start from the same cloud.
  EXPECT_EQ(plan.task(0, 0).seed, plan.task(1, 0).seed);
}

TEST(Sampling, LatinHypercubeHasOneDrawPerStratum) {
  io::SampledParameter u{"a", {"uniform", 0.0, 1.0, 0.0, 1.0}, ""};
  io::SampledParameter n{"b", {"normal", 10.0, 2.0, 7.0, 12.0}, ""};
  const auto s = ensemble::draw_samples("latin_hypercube", 50, {u, n}, 42);
  std::vector<int> strata(50, 0);
  for (const auto& row : s) {
    ++strata[std::min(49, int(row[0] * 50))];
    EXPECT_GE(row[1], 7.0);
    EXPECT_LE(row[1], 12.0);
  }
  for (int c : strata) EXPECT_EQ(c, 1);
  // The truncated normal's strata are equal-probability: its mean is the truncated mean.
  // E[X | 7 <= X <= 12] for N(10, 2): 10 + 2 (phi(-1.5) - phi(1)) / (Phi(1) - Phi(-1.5)) = 9.7096.
  double m = 0;
  for (const auto& row : s) m += row[1] / 50;
  EXPECT_NEAR(m, 9.7096, 0.02);  // LHS error of the mean is far below the MC sd 0.17
}

TEST(Sampling, LognormalQuantiles) {
  const io::Distribution d{"lognormal", 2.0, 0.5};
  EXPECT_NEAR(ensemble::quantile(d, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(ensemble::quantile(d, 0.8413447460685429), 2.0 * std::exp(0.5), 1e-9);
}

}  // namespace
}  // namespace liq
