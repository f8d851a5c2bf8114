// `liq calibrate` end to end under mpirun on the quick material (issue 14, item 4): a rolling
// friction recovered from a target the DEM itself made on the fit's own packings, which only
// common random numbers make exact (the preparation frozen, every trial shearing the same
// packings); and the requests refused before anything runs. The fit's statistics (coverage,
// the ill-posed rule) are tested on analytic models in unit/calibration_test.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "io/hdf5_file.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

// Monotonic CU of the quick specimen to 0.1% (the initial modulus is the slope over the first
// 0.05%). The quick material's density limits are given, so no test run measures them.
void write_base(const fs::path& dir, const std::string& name, const std::string& extra) {
  std::ofstream f(dir / name);
  f << "material: " << test::config_path("materials/silty_sand_modulus.yaml") << "\n"
    << "specimen:\n  geometry: periodic\n  particles: 600\n  size_scale: 17.6\n  relative_density: 0.4\n"
    << "  density_limits: [[0, 0.4325], [0.05, 0.4669], [0.1, 0.4909], [0.2, 0.5315], [0.3, 0.5569], "
       "[0.5, 0.5862], [1, 0.6459]]\n"
    << extra << "consolidation:\n  sigma3: 100.0e3\nloading:\n  test: monotonic\n  axial_strain: 0.001\n"
    << "output:\n  interval: 1.0e-4\ncache_dir: " << test::test_cache_dir() << "\n";
}

void write_study(const fs::path& dir, const std::string& name, const std::string& base, const std::string& extra = "") {
  std::ofstream f(dir / name);
  f << "name: " << name.substr(0, name.find('.')) << "\nseed: 7\nbase: " << base << "\npackings: 2\n" << extra;
}

void write_measured(const fs::path& dir, double modulus) {
  std::ofstream f(dir / "measured.yaml");
  f << "name: dem_target\nreference: \"the DEM at mu_r 0.05 (truth.yaml)\"\ntests:\n"
    << "  - id: cu\n    test: monotonic_cu\n    source: lab\n    provenance: \"truth.h5\"\n"
    << "    conditions:\n      sigma3c: {value: 100, unit: kPa, provenance: \"truth.yaml\"}\n"
    << "      Dr: {value: 40, unit: \"%\", provenance: \"truth.yaml\"}\n"
    << "    outcomes:\n      initial_modulus: {value: " << modulus / 1e6 << ", unit: MPa, sd: " << 0.05 * modulus / 1e6
    << ", provenance: \"truth.h5\"}\n";
}

std::vector<std::string> calibrate_argv(const fs::path& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> argv = {"mpirun", "-np", "2", "--mca", "btl", "self,vader",
                                   std::string(LIQ_BINARY_DIR) + "/liq", "calibrate",
                                   "--measured", (dir / "measured.yaml").string(),
                                   "--study", (dir / "fit.yaml").string(), "-o", (dir / "cal.h5").string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

TEST(CalibrateLong, RecoversARollingFrictionOnItsOwnPackings) {
  const fs::path dir = fresh_dir("calibrate_recovery");
  // The truth: mu_r 0.05 in shearing, the packing prepared at the fit's start point (0.1), as
  // the calibration freezes it; the same study seed, so the same packings.
  write_base(dir, "fit_base.yaml", "");
  write_base(dir, "truth_base.yaml", "  preparation_contact: {rolling: {law: rrlinear, mu_r: 0.1}}\n");
  write_study(dir, "fit.yaml", "fit_base.yaml");
  write_study(dir, "truth.yaml", "truth_base.yaml",
              "set:\n  material.contact.rolling.law: rrlinear\n  material.contact.rolling.mu_r: 0.05\n");
  const auto truth = ensemble_argv(2, (dir / "truth.yaml").string(), (dir / "truth.h5").string(), {"-q"});
  ASSERT_EQ(run(truth, (dir / "truth.log").string()), 0) << read_file((dir / "truth.log").string());
  double modulus = 0;
  {
    const io::H5File f = io::H5File::open_read((dir / "truth.h5").string());
    const io::H5Group reps = f.root().open_group("replicas");
    const auto ids = reps.children();
    ASSERT_EQ(ids.size(), 2u);
    for (const auto& id : ids) modulus += reps.open_group(id).open_group("result").attr_double("initial_modulus") / 2;
  }
  write_measured(dir, modulus);

  const std::vector<std::string> extra = {"--free", "material.contact.rolling.mu_r=0:0.2:0.1", "--target",
                                          "initial_modulus", "--max-rounds", "1", "--freeze-preparation", "--set",
                                          "material.contact.rolling.law=rrlinear"};
  const std::string log = (dir / "cal.log").string();
  // Exit 3, `inconsistent`: the fit describes the frozen packings, and the material as shipped
  // (its packings prepared with mu_r 0.05, not 0.1) gives another modulus, beyond the target's
  // sigma, with no round left to refit: what --freeze-preparation fits is that packing.
  ASSERT_EQ(run(calibrate_argv(dir, extra), log), 3) << read_file(log);
  const std::string out = read_file(log);
  EXPECT_NE(out.find("as shipped (prepared with its own contact law and density limits, NOT consistent"),
            std::string::npos) << out;

  // Every trial printed, and the same trials in the record.
  const std::regex trial_line("trial_[0-9]+ +material\\.contact\\.rolling\\.mu_r=");
  const long printed = std::distance(std::sregex_iterator(out.begin(), out.end(), trial_line), std::sregex_iterator());
  const io::H5File rec = io::H5File::open_read((dir / "cal.h5").string());
  const io::H5Group root = rec.root();
  EXPECT_EQ(root.attr_text("ended"), "inconsistent");
  EXPECT_EQ(long(root.open_group("trials").read_doubles("chi2").size()), printed);
  EXPECT_GE(printed, 4);  // the start, its two stencil points, at least one step

  // Recovered: on the truth's own packings the target lies on the fitted surface, so the fit
  // finds mu_r to the minimiser's tolerance; 0.005 (2.5% of the prior) leaves room for the
  // surface's kinks between 0.05 and the stencil points. Without common random numbers the
  // packings' scatter of the modulus (~50% at 600 spheres) would put it anywhere in the prior.
  const io::H5Group fr = root.open_group("free");
  const double mu_r = fr.read_doubles("value").at(0);
  EXPECT_NEAR(mu_r, 0.05, 0.005);
  EXPECT_LE(fr.read_doubles("lo95").at(0), 0.05);
  EXPECT_GE(fr.read_doubles("hi95").at(0), 0.05);

  // Common random numbers: every trial sheared the truth's packings (the digest is taken after
  // preparation, before the trial's own contact law takes over).
  const auto truth_digests = strings((dir / "truth.h5").string(), "replica_table", "packing_digest");
  long trials_seen = 0;
  for (const auto& e : fs::directory_iterator(dir / "cal.trials"))
    if (e.path().filename().string().rfind("trial_", 0) == 0) {
      ++trials_seen;
      EXPECT_EQ(strings(e.path().string(), "replica_table", "packing_digest"), truth_digests) << e.path();
    }
  EXPECT_GE(trials_seen, 4);

  // The calibrated material beside the record: the base material with the rolling law and the
  // fitted mu_r, readable as a material file.
  const fs::path material = dir / "cal.material.yaml";
  ASSERT_TRUE(fs::exists(material)) << out;
  const YAML::Node m = YAML::LoadFile(material.string());
  EXPECT_EQ(m["name"].as<std::string>(), "silty_sand_modulus_calibrated");
  EXPECT_EQ(m["contact"]["rolling"]["law"].as<std::string>(), "rrlinear");
  EXPECT_NEAR(m["contact"]["rolling"]["mu_r"].as<double>(), mu_r, 1e-5);
  EXPECT_NE(read_file(material.string()).find("liq calibrate --measured"), std::string::npos);
}

// What makes a calibration's trial points common random numbers: with the preparation's
// rolling law frozen, two rolling frictions in shearing start from one packing (without it,
// each rolling friction prepares a packing of its own: the long recovery test would miss).
TEST(Calibrate, TrialPointsShearOnePacking) {
  const fs::path dir = fresh_dir("calibrate_packing");
  write_base(dir, "base.yaml", "  seed: 3\n");
  const auto digest = [&](const std::string& name, std::vector<std::string> set) {
    std::vector<std::string> argv = {std::string(LIQ_BINARY_DIR) + "/liq", "run", (dir / "base.yaml").string(), "-q",
                                     "-o", (dir / (name + ".h5")).string(), "--set",
                                     "material.contact.rolling.law=rrlinear"};
    for (const auto& s : set) argv.insert(argv.end(), {"--set", s});
    EXPECT_EQ(run(argv, (dir / (name + ".log")).string()), 0) << read_file((dir / (name + ".log")).string());
    return io::H5File::open_read((dir / (name + ".h5")).string()).root().open_group("result").attr_text("packing_digest");
  };
  const std::string frozen = "specimen.preparation_contact={rolling: {law: rrlinear, mu_r: 0.1}}";
  const std::string a = digest("a", {frozen, "material.contact.rolling.mu_r=0.05"});
  const std::string b = digest("b", {frozen, "material.contact.rolling.mu_r=0.15"});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 16u);
}

TEST(Calibrate, RefusesBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("calibrate_refusal");
  write_base(dir, "fit_base.yaml", "");
  write_study(dir, "fit.yaml", "fit_base.yaml");
  write_measured(dir, 50e6);
  // Two free parameters for one target: refused, both named, no replica run.
  const std::string log = (dir / "two.log").string();
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.contact.normal.E_c=1e8:4e8", "--free",
                                     "material.contact.tangential.mu=0.2:0.7", "--target", "initial_modulus"}),
                log),
            2);
  const std::string out = read_file(log);
  EXPECT_NE(out.find("'material.contact.normal.E_c'"), std::string::npos) << out;
  EXPECT_NE(out.find("'material.contact.tangential.mu'"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "cal.trials")) << "a refused calibration ran trials";

  // A malformed prior names the option and the form.
  const std::string bad = (dir / "bad.log").string();
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.contact.normal.E_c=4e8:1e8"}), bad), 2);
  EXPECT_NE(read_file(bad).find("--free 'material.contact.normal.E_c=4e8:1e8': HI must exceed LO"), std::string::npos)
      << read_file(bad);

  // A DEM density outside (0, 1) names the option and the range.
  const std::string dem = (dir / "dem.log").string();
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.contact.normal.E_c=1e8:4e8", "--target", "initial_modulus",
                                     "--dem-relative-density", "1.5"}),
                dem),
            2);
  EXPECT_NE(read_file(dem).find("--dem-relative-density 1.5: outside (0, 1)"), std::string::npos) << read_file(dem);
  // 0 is given, not "none": refused too (the lab's Dr is used only when the option is absent).
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.contact.normal.E_c=1e8:4e8", "--target", "initial_modulus",
                                     "--dem-relative-density", "0"}),
                dem),
            2);
  EXPECT_NE(read_file(dem).find("--dem-relative-density 0: outside (0, 1)"), std::string::npos) << read_file(dem);

  // A free key outside the contact law would prepare new packings at every trial point.
  const std::string damping = (dir / "damping.log").string();
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.local_damping=0.3:0.9", "--target", "initial_modulus"}), damping),
            2);
  EXPECT_NE(read_file(damping).find("contact-law parameters only"), std::string::npos) << read_file(damping);

  // A key no replica has: the config error, file and key, before anything runs.
  const std::string key = (dir / "key.log").string();
  EXPECT_EQ(run(calibrate_argv(dir, {"--free", "material.contact.normal.E_x=1e8:4e8", "--target", "initial_modulus"}), key),
            2);
  EXPECT_NE(read_file(key).find("E_x"), std::string::npos) << read_file(key);
  EXPECT_FALSE(fs::exists(dir / "cal.trials"));
}

}  // namespace
}  // namespace liq
