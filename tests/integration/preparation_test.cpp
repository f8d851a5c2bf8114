// Preparation to a target Dr (issue 15, item 2) and the specimen cache.
#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "lab/density_limits.hpp"
#include "lab/friction_descent.hpp"
#include "lab/records.hpp"
#include "lab/replica_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;

// Friction descent reaches the target Dr within the preparation's tolerance (0.015) in at most
// two compressions. One friction per compression does not on these clouds (the quick replica,
// 600 spheres, Dr 0.4; bench/preparation: seeds 2 and 3 end at Dr 0.379 and 0.416 after five
// compressions each), so a descent that stopped after its first compression, or took its
// friction steps without undoing an overshoot, fails here. The whole specimen's void ratio is
// checked, measured afresh. (At 300 spheres the packings jump past the band more often.)
TEST(Preparation, FrictionDescentReachesTheTargetDrInAtMostTwoCompressions) {
  auto spec = test::quick_spec();
  const double s3 = spec.consolidation.sigma3;
  const auto limits = lab::density_limits(spec.material, spec.specimen, s3, test::test_cache_dir(), nullptr);
  const double tolerance = 0.015 * (limits.e_max - limits.e_min);
  const double e_target = limits.void_ratio(spec.specimen.relative_density);
  test::Silent quiet;
  for (int seed : {2, 3}) {
    spec.specimen.seed = seed;
    const lab::Specimen s = lab::prepare_by_friction_descent(spec.material, spec.specimen, 600, s3, limits,
                                                             e_target, tolerance, quiet);
    const double e = lab::measured_void_ratio(*s.cell, s.d50);
    EXPECT_EQ(e, s.void_ratio) << "seed " << seed << ": the reported void ratio is the specimen's";
    EXPECT_LE(std::abs(e - e_target), tolerance)
        << "seed " << seed << ": Dr " << limits.relative_density(e) << " after " << s.attempts
        << " compressions and " << s.descent_steps << " friction steps";
    EXPECT_LE(s.attempts, 2) << "seed " << seed;
    EXPECT_LT(s.equilibrium.unbalanced_ratio, 1e-3) << "seed " << seed << ": left in equilibrium";
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A replica whose specimen comes from the cache is the replica that prepared it: the same
// result and the same records, bit for bit; only its cost says the preparation was restored.
// Breaking the restore (a scalar of the specimen or its friction state not carried, the state
// saved after the material's friction is set) changes the records or stops the second run
// hitting, which this test names.
void expect_cached_replica_is_the_prepared_one(const std::string& method) {
  SCOPED_TRACE(method);
  const fs::path dir = fs::path(LIQ_BINARY_DIR) / ("test-specimen-cache-" + method);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(test::test_cache_dir()))  // the limits, not a specimen
    if (e.path().filename().string().rfind("density_limits_", 0) == 0) fs::copy(e.path(), dir / e.path().filename());
  const auto spec = io::read_replica_spec(test::config_path("quick_uncalibrated.yaml"),
                                          {"specimen.particles=300", "specimen.seed=2", "loading.cycles=2",
                                           "specimen.preparation=" + method, "cache_dir=" + dir.string()});
  const lab::ReplicaResult a = test::run_quiet(spec);
  const lab::ReplicaResult b = test::run_quiet(spec);
  ASSERT_EQ(a.status, "ok") << a.reason;
  ASSERT_EQ(b.status, "ok") << b.reason;
  ASSERT_EQ(a.cost[1].stage, "preparation");
  EXPECT_GE(a.cost[1].attempts, 1);
  EXPECT_GT(a.cost[1].steps, 0);
  EXPECT_EQ(b.cost[1].attempts, 0) << "the second run restored the first's specimen";
  EXPECT_EQ(b.cost[1].steps, 0);
  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t k = 0; k < a.stages.size(); ++k) {  // the specimen's own steps and equilibrium, kept
    EXPECT_EQ(a.stages[k].steps, b.stages[k].steps) << a.stages[k].stage;
    EXPECT_TRUE(same_bits(a.stages[k].equilibrium.stress_error, b.stages[k].equilibrium.stress_error)) << a.stages[k].stage;
    EXPECT_TRUE(same_bits(a.stages[k].equilibrium.unbalanced_ratio, b.stages[k].equilibrium.unbalanced_ratio)) << a.stages[k].stage;
    EXPECT_TRUE(same_bits(a.stages[k].equilibrium.kinetic, b.stages[k].equilibrium.kinetic)) << a.stages[k].stage;
  }
  EXPECT_EQ(a.packing_digest, b.packing_digest);
  for (const auto& f : lab::result_fields()) {
    if (std::string(f.name) == "wall_seconds" || std::string(f.name) == "seconds_per_cycle") continue;
    EXPECT_TRUE(same_bits(a.*f.member, b.*f.member)) << f.name << ": " << a.*f.member << " vs " << b.*f.member;
  }
  ASSERT_EQ(a.series.size(), b.series.size());
  ASSERT_GT(a.series.size(), 10u);
  for (std::size_t k = 0; k < a.series.size(); ++k)
    for (const auto& f : lab::state_fields())
      ASSERT_TRUE(same_bits(a.series[k].*f.member, b.series[k].*f.member))
          << "record " << k << ", " << f.name << ": " << a.series[k].*f.member << " vs " << b.series[k].*f.member;
  fs::remove_all(dir);
}

// Both friction preparations: the descent may end in a restore of its own closest state, the
// single-friction one never restores, so between them a state the checkpoint misses would show.
TEST(Preparation, ACachedSpecimenGivesTheSameReplicaBitForBit) {
  expect_cached_replica_is_the_prepared_one("friction_descent");
  expect_cached_replica_is_the_prepared_one("friction");
}

// fixed_friction is the descent's first compression: where the descent keeps that compression
// (seed 1 of the quick replica lands within the tolerance at once), the two are one packing, bit
// for bit, which is what lets a study pair them on shared clouds. Where the descent goes on
// (seed 2), fixed_friction keeps its friction and its own void ratio, and claims no tolerance.
TEST(Preparation, FixedFrictionIsTheDescentsFirstCompression) {
  auto run = [](const std::string& method, int seed) {
    return test::run_quiet(io::read_replica_spec(
        test::config_path("quick_uncalibrated.yaml"),
        {"specimen.seed=" + std::to_string(seed), "loading.cycles=1", "specimen.preparation=" + method,
         "cache_dir=" + test::test_cache_dir()}));
  };
  const lab::ReplicaResult descent = run("friction_descent", 1), fixed = run("fixed_friction", 1);
  ASSERT_EQ(descent.status, "ok") << descent.reason;
  ASSERT_EQ(fixed.status, "ok") << fixed.reason;
  ASSERT_EQ(descent.mu_prep, fixed.mu_prep) << "seed 1: the descent was expected to keep its first compression";
  EXPECT_EQ(descent.packing_digest, fixed.packing_digest);
  EXPECT_EQ(descent.e_reached, fixed.e_reached);
  EXPECT_EQ(fixed.Dr_tolerance, 0.0);
  EXPECT_EQ(fixed.cost[1].attempts, 1);
  const lab::ReplicaResult descended = run("friction_descent", 2), kept = run("fixed_friction", 2);
  ASSERT_EQ(kept.status, "ok") << kept.reason;
  EXPECT_EQ(kept.mu_prep, fixed.mu_prep) << "one friction for every packing";
  EXPECT_NE(descended.mu_prep, kept.mu_prep) << "seed 2: the descent lowers the friction";
  EXPECT_NE(descended.packing_digest, kept.packing_digest);
}

}  // namespace
}  // namespace liq
