// Bad configuration (issue 3, acceptance 10): each mistake gives one error naming the file, the
// line, the key and the valid range, before any work is done (the stable-step check, which
// needs the specimen's contacts, as the replica's failure reason).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "io/config_reader.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {
namespace fs = std::filesystem;

// The quick config copied to a scratch file with one line replaced; returns its path.
std::string quick_with(const std::string& from, const std::string& to) {
  std::ifstream in(config_path("quick_uncalibrated.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  // The material path is relative to the config: point it back at configs/materials.
  const std::string mat = "material: materials/";
  text.replace(text.find(mat), mat.size(), "material: " + config_path("materials/"));
  const fs::path dir = fs::temp_directory_path() / ("liq-config-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << text;
  return file.string();
}

// The quick config over a copy of its material with one line replaced; returns the material's
// path (the config sits beside it as quick_uncalibrated.yaml).
std::string material_with(const std::string& from, const std::string& to) {
  std::ifstream in(config_path("materials/silty_sand_modulus.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path dir = fs::temp_directory_path() / ("liq-material-test-" + std::to_string(::getpid()));
  fs::create_directories(dir / "materials");
  std::ofstream(dir / "materials" / "silty_sand_modulus.yaml") << text;
  fs::copy_file(config_path("quick_uncalibrated.yaml"), dir / "quick_uncalibrated.yaml", fs::copy_options::overwrite_existing);
  return (dir / "materials" / "silty_sand_modulus.yaml").string();
}
std::string quick_beside(const std::string& material) {
  return (fs::path(material).parent_path().parent_path() / "quick_uncalibrated.yaml").string();
}

int line_of(const std::string& file, const std::string& fragment) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find(fragment) != std::string::npos) return n;
  }
  return -1;
}

std::string error_of(const std::string& file, std::vector<std::string> overrides = {}) {
  try {
    io::read_replica_spec(file, overrides);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << file;
  return "";
}

void expect_all(const std::string& what, std::initializer_list<std::string> fragments) {
  for (const auto& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' missing in: " << what;
}

TEST(ConfigErrors, UnknownKeySuggestsTheNearestValidKey) {
  const std::string f = quick_with("  seed: 1", "  sede: 1");
  expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "sede")) + ":", "unknown key 'specimen.sede'",
                           "did you mean 'seed'", "valid here:"});
}

TEST(ConfigErrors, MisspeltRequiredKeyIsReportedAsTheMisspelling) {
  const std::string f = quick_with("relative_density: 0.4", "relativ_density: 0.4");
  expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "relativ_density")) + ":",
                           "unknown key 'specimen.relativ_density'", "did you mean 'relative_density'",
                           "range [0, 1]"});
}

TEST(ConfigErrors, WrongType) {
  const std::string f = quick_with("frequency: 1.0", "frequency: fast");
  expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "frequency")) + ":", "'loading.frequency'",
                           "'fast' is not a number", "range (0, inf) Hz"});
  const std::string g = quick_with("particles: 600", "particles: [600]");
  expect_all(error_of(g), {g + ":" + std::to_string(line_of(g, "particles")) + ":", "'specimen.particles'",
                           "must be an integer in [50, 10000000]"});
}

TEST(ConfigErrors, RelativeDensityOutsideZeroOne) {
  for (const char* v : {"1.5", "-0.1"}) {
    const std::string f = quick_with("relative_density: 0.4", std::string("relative_density: ") + v);
    expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "relative_density")) + ":",
                             "'specimen.relative_density'", std::string("= ") + v, "outside [0, 1]"});
  }
}

// The keys a calibration freezes the preparation with (liq calibrate).
TEST(ConfigErrors, FrozenPreparationKeys) {
  const std::string f = quick_with("relative_density: 0.4",
                                   "relative_density: 0.4\n  density_limits: [[0, 0.45], [0.5, 0.44]]");
  expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "density_limits")) + ":", "'specimen.density_limits'",
                           "rise in both"});
  expect_all(error_of(config_path("quick_uncalibrated.yaml"), {"specimen.density_limits=[[0, 0.45]]"}),
             {"(--set specimen.density_limits)", "at least two rows"});
  expect_all(error_of(config_path("quick_uncalibrated.yaml"), {"specimen.preparation_contact={roling: {mu_r: 0.1}}"}),
             {"'specimen.preparation_contact'", "unknown slot 'roling'"});
  // A parameter laid over the material's law is checked against that law.
  expect_all(error_of(config_path("quick_uncalibrated.yaml"), {"specimen.preparation_contact={rolling: {law: rrlinear}}"}),
             {"preparation_contact", "mu_r"});
  // Laid over the material's own law, a preparation friction changes the replica's inputs.
  const auto a = io::read_replica_spec(config_path("quick_uncalibrated.yaml"));
  const auto b = io::read_replica_spec(config_path("quick_uncalibrated.yaml"),
                                       {"specimen.preparation_contact={rolling: {law: rrlinear, mu_r: 0.1}}"});
  ASSERT_TRUE(b.specimen.preparation_contact.has_value());
  EXPECT_EQ(b.specimen.preparation_contact->rolling.name, "rrlinear");
  EXPECT_EQ(b.specimen.preparation_contact->normal.params.values, a.material.contact.normal.params.values);
  EXPECT_NE(a.resolved_yaml, b.resolved_yaml);
}

TEST(ConfigErrors, NegativeFrequency) {
  const std::string f = quick_with("frequency: 1.0", "frequency: -2.0");
  expect_all(error_of(f), {f + ":" + std::to_string(line_of(f, "frequency")) + ":", "'loading.frequency'",
                           "= -2", "outside (0, inf) Hz"});
}

TEST(ConfigErrors, OverrideErrorsNameTheOverride) {
  const std::string what = error_of(config_path("quick_uncalibrated.yaml"), {"loading.amplitude=-5"});
  expect_all(what, {"quick_uncalibrated.yaml (--set loading.amplitude)", "'loading.amplitude'", "outside (0, inf) Pa"});
  expect_all(error_of(config_path("quick_uncalibrated.yaml"), {"loading.amplitud=5"}),
             {"(--set loading.amplitud)", "did you mean 'amplitude'"});
}

TEST(ConfigErrors, ContactLawKeysAreCheckedAgainstTheLaw) {
  const std::string rolling = "  rolling: {law: none}";
  {
    const std::string m = material_with(rolling, "  rolling: {law: rrlinear, mu_rr: 0.1}");
    expect_all(error_of(quick_beside(m)), {m + ":" + std::to_string(line_of(m, "mu_rr")) + ":",
                                           "unknown key", "mu_rr", "did you mean 'mu_r'"});
  }
  {
    const std::string m = material_with(rolling, "  rolling: {law: rrlinear, mu_r: -0.1}");
    expect_all(error_of(quick_beside(m)),
               {m + ":" + std::to_string(line_of(m, "mu_r")) + ":", "mu_r", "outside [0, 100]"});
  }
  {
    const std::string m = material_with(rolling, "  rolling: {law: rrlinear}");
    expect_all(error_of(quick_beside(m)), {m + ":", "'mu_r' is required", "[0, 100]"});
  }
  {
    const std::string m = material_with(rolling, "  rolling: {law: rollin}");
    expect_all(error_of(quick_beside(m)), {m + ":", "rollin", "rrlinear"});
  }
  {  // rrlinear takes kr = ks*Rbar^2 from a constant shear stiffness
    const std::string m = material_with(
        "  tangential: {law: coulomb, kappa: 1.0, mu: 0.5}",
        "  tangential: {law: mindlin, G: 1.0e9, mu: 0.5}\n  rolling: {law: rrlinear, mu_r: 0.1}");
    std::string what = error_of(quick_beside(m));
    expect_all(what, {m + ":", "rrlinear", "mindlin", "coulomb"});
  }
  {
    const std::string m = material_with(
        "local_damping: 0.7", "local_damping: 0.7\neffects: [{effect: fluid_drag, eat: 1.0e-3}]");
    expect_all(error_of(quick_beside(m)), {m + ":" + std::to_string(line_of(m, "eat")) + ":",
                                           "effects[1].eat", "did you mean 'eta'"});
  }
  {
    const std::string m = material_with(
        "local_damping: 0.7", "local_damping: 0.7\neffects: [{effect: fluid_drug}]");
    expect_all(error_of(quick_beside(m)), {m + ":", "fluid_drug", "fluid_drag"});
  }
  {
    const std::string m = material_with(
        "local_damping: 0.7",
        "local_damping: 0.7\neffects: [{effect: lubrication, h_min: 0.05, h_cut: 0.02}]");
    expect_all(error_of(quick_beside(m)), {m + ":" + std::to_string(line_of(m, "h_min")) + ":",
                                           "effects[1].effect", "h_min", "below h_cut"});
  }
  {
    const std::string m = material_with(
        "local_damping: 0.7", "local_damping: 0.7\neffects: [{effect: fluid_drag, eta: -1.0}]");
    expect_all(error_of(quick_beside(m)), {m + ":", "eta", "outside [0, 10] Pa s"});
  }
  {
    const std::string m = material_with("  normal: {law: linear, E_c: 1.5e8}",
                                        "  normal: {law: hertz, G: 1.0e9, nu: 0.7}");
    expect_all(error_of(quick_beside(m)),
               {m + ":" + std::to_string(line_of(m, "hertz")) + ":", "nu", "outside [0, 0.499]"});
  }
}

// The stable step depends on the specimen's contacts, so it is checked once the specimen exists:
// the replica stops, marked failed, with the located message (never runs unstable).
TEST(ConfigErrors, TimestepAboveTheStableStep) {
  const std::string f = quick_with("output:", "timestep:\n  dt: 1.0e-5\noutput:");
  auto spec = io::read_replica_spec(f, {"cache_dir=" + test_cache_dir()});
  const auto res = run_quiet(spec);
  EXPECT_EQ(res.status, "failed");
  expect_all(res.reason, {f + ":" + std::to_string(line_of(f, "dt:")) + ":", "'timestep.dt'", "= 1e-05 s",
                          "above the stable step", "valid range (0, "});
  EXPECT_FALSE(res.liquefied);
  EXPECT_FALSE(res.censored);
}

}  // namespace
}  // namespace liq::test
