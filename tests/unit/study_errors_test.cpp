// Bad study files (issue 4, acceptance 8): each error names the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "ensemble/plan.hpp"
#include "io/config_reader.hpp"
#include "io/study_spec.hpp"
#include "support/lab_fixtures.hpp"

namespace liq {
namespace {

std::string write(const std::string& body) {
  const auto p = std::filesystem::path(LIQ_BINARY_DIR) / "study_errors.yaml";
  std::ofstream f(p);
  f << "name: bad\nbase: " << test::config_path("quick_uncalibrated.yaml") << "\n" << body;
  return p.string();
}

// The message of the error a study raises when read and planned.
std::string error_of(const std::string& body) {
  try {
    ensemble::make_plan(io::read_study_spec(write(body)));
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_error(const std::string& body, int line, const std::vector<std::string>& parts) {
  const std::string m = error_of(body);
  EXPECT_NE(m.find("study_errors.yaml:" + std::to_string(line) + ":"), std::string::npos) << m;
  for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' missing in: " << m;
}

TEST(StudyErrors, UnknownFactorKeySuggestsTheNearestKey) {
  expect_error("factors:\n  loading.amplitud: [30.0e3]\n", 4,
               {"factors.loading.amplitud", "unknown key", "did you mean 'amplitude'"});
}

TEST(StudyErrors, FactorLevelOutOfRange) {
  expect_error("factors:\n  specimen.relative_density: [0.4, 1.3]\n", 4,
               {"level '1.3'", "relative_density", "[0, 1]"});
}

TEST(StudyErrors, EmptyRanges) {
  expect_error("factors:\n  loading.amplitude: []\n", 4, {"factors.loading.amplitude", "empty list"});
  expect_error("sampling:\n  design: monte_carlo\n  samples: 4\n  parameters:\n"
               "    material.local_damping: {distribution: uniform, min: 0.7, max: 0.7}\n",
               7, {"max", "above min"});
}

TEST(StudyErrors, InconsistentDesigns) {
  // A design with nothing to sample.
  expect_error("sampling:\n  design: latin_hypercube\n  samples: 8\n  parameters: {}\n", 6,
               {"sampling.parameters", "at least one parameter"});
  // A key varied two ways.
  expect_error("set:\n  loading.amplitude: 30.0e3\nfactors:\n  loading.amplitude: [30.0e3, 40.0e3]\n", 6,
               {"factors.loading.amplitude", "also set under 'set'"});
  // A fixed replica count and a precision target.
  expect_error("packings: 4\nprecision:\n  half_width: 0.2\n", 3, {"packings", "precision target"});
  // Fewer cap than pilots.
  expect_error("precision:\n  half_width: 0.2\n  pilot: 5\n  max_replicas: 3\n", 6,
               {"precision.max_replicas", "[5, 100000]"});
  // A sampled parameter with an unknown distribution.
  expect_error("sampling:\n  design: monte_carlo\n  samples: 4\n  parameters:\n"
               "    material.local_damping: {distribution: beta, min: 0.5, max: 0.9}\n",
               7, {"distribution", "uniform, normal, lognormal"});
}

TEST(StudyErrors, UnknownTopLevelKey) {
  expect_error("pakings: 4\n", 3, {"unknown key 'pakings'", "did you mean 'packings'"});
}

TEST(StudyErrors, SampledParameterThatIsNoReplicaKey) {
  expect_error("sampling:\n  design: monte_carlo\n  samples: 2\n  parameters:\n"
               "    material.contact.tangential.muu: {distribution: uniform, min: 0.3, max: 0.6}\n",
               7, {"muu", "unknown key"});
}

}  // namespace
}  // namespace liq
