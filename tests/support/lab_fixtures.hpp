#pragma once
// Replica specs for the lab tests, read from the project's own configs (so the tests run what
// users run), with `--set`-style overrides. The DEM density limits are cached in the build
// tree, so they are measured once per build, not once per test.
#include <string>
#include <vector>

#include "io/replica_spec.hpp"
#include "lab/replica.hpp"

namespace liq::test {

inline std::string config_path(const std::string& relative) {
  return std::string(LIQ_SOURCE_DIR) + "/configs/" + relative;
}

inline std::string test_cache_dir() { return std::string(LIQ_BINARY_DIR) + "/test-cache"; }

inline io::ReplicaSpec lab_spec(const std::string& config, std::vector<std::string> overrides = {}) {
  overrides.push_back("cache_dir=" + test_cache_dir());
  return io::read_replica_spec(config_path(config), overrides);
}

// The uncalibrated quick replica: it liquefies within a few cycles, so the tests of mechanics
// (criteria, drainage, restart, failures) stay short; configs/quick.yaml is the calibrated one.
inline io::ReplicaSpec quick_spec(std::vector<std::string> overrides = {}) {
  return lab_spec("quick_uncalibrated.yaml", std::move(overrides));
}

struct Silent : lab::Progress {};

inline lab::ReplicaResult run_quiet(const io::ReplicaSpec& spec) {
  Silent s;
  return lab::run_replica(spec, s);
}

}  // namespace liq::test
