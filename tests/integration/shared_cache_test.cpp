// Two replicas that start together on a material whose density limits are not cached yet: one
// measures them, the other waits for its file and reads it (a study's replicas would otherwise
// each measure the same limits, minutes apiece at 2000 spheres). Read from each replica file's
// cost breakdown (/cost: the density limits' steps are 0 when they came from the cache). A
// material that differs in its sliding friction alone shares the entry.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {
namespace fs = std::filesystem;

long density_limit_steps(const std::string& file) {
  const io::H5Group cost = io::H5File::open_read(file).root().open_group("cost");
  return cost.open_group("00_density_limits").attr_long("steps");
}

TEST(SharedCache, ConcurrentReplicasMeasureTheDensityLimitsOnce) {
  const fs::path dir = fs::path(LIQ_BINARY_DIR) / "test-shared-cache";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A 300-sphere specimen of the quick material (its own cache entry, in a fresh directory):
  // ~10 s of density limits, one cycle of loading.
  const std::string run = std::string(LIQ_BINARY_DIR) + "/liq run " + config_path("quick_uncalibrated.yaml") +
                          " --set specimen.particles=300 --set loading.cycles=1 --set cache_dir=" +
                          (dir / "cache").string() + " -o " + (dir / "replica").string();
  const std::string both = "(" + run + "1.h5 --set specimen.seed=2 2> " + (dir / "1.log").string() + " & " + run +
                           "2.h5 --set specimen.seed=3 2> " + (dir / "2.log").string() + " & wait)";
  ASSERT_EQ(std::system(both.c_str()), 0);
  const long a = density_limit_steps((dir / "replica1.h5").string());
  const long b = density_limit_steps((dir / "replica2.h5").string());
  EXPECT_TRUE((a > 0) != (b > 0)) << "density-limit steps " << a << " and " << b << ": exactly one replica measures";
  EXPECT_GT(a + b, 100000) << "the measuring one ran the seven preparations";
  const io::H5Group r1 = io::H5File::open_read((dir / "replica1.h5").string()).root().open_group("result");
  const io::H5Group r2 = io::H5File::open_read((dir / "replica2.h5").string()).root().open_group("result");
  EXPECT_EQ(r1.attr_double("e_min_dem"), r2.attr_double("e_min_dem"));
  EXPECT_EQ(r1.attr_double("e_max_dem"), r2.attr_double("e_max_dem"));
  // The limits are measured under mu_prep, so another sliding friction (a calibration's trial
  // points, its as-shipped check) reads the same entry instead of measuring them again.
  const std::string other = run + "3.h5 --set specimen.seed=2 --set material.contact.tangential.mu=1.0 2> " +
                            (dir / "3.log").string();
  ASSERT_EQ(std::system(other.c_str()), 0);
  EXPECT_EQ(density_limit_steps((dir / "replica3.h5").string()), 0) << "mu 1.0 measured the limits again";
  const io::H5Group r3 = io::H5File::open_read((dir / "replica3.h5").string()).root().open_group("result");
  EXPECT_EQ(r1.attr_double("e_min_dem"), r3.attr_double("e_min_dem"));
}

}  // namespace
}  // namespace liq::test
