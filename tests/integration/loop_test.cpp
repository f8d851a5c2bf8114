// `liq loop` and `liq synth`: the requests refused before any replica runs, each naming what is
// wrong (file:line:key for a measured set, the key for a study, the option for the rest). The
// loop's judgement is tested on an analytic model (unit/loop_attribution_test); a reduced but
// real proof runs in CI (bench/loop/run.sh).
#include <fstream>

#include <gtest/gtest.h>

#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

const char* kMeasured = R"(name: two_tests
reference: "a test set"
tests:
  - id: a
    test: cyclic
    source: lab
    provenance: "row 1"
    conditions:
      sigma3c: {value: 100, unit: kPa}
      sigma_d: {value: 35, unit: kPa}
      f: {value: 1, unit: Hz}
    outcomes:
      N_L: {value: 5, unit: cycles}
  - id: b
    test: cyclic
    source: lab
    provenance: "row 2"
    conditions:
      sigma3c: {value: 100, unit: kPa}
      sigma_d: {value: 45, unit: kPa}
      f: {value: 1, unit: Hz}
    outcomes:
      N_L: {value: 3, unit: cycles}
)";

std::vector<std::string> liq(const std::string& command, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {std::string(LIQ_BINARY_DIR) + "/liq", command};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

struct Refusal {
  std::string what;
  std::vector<std::string> args;
  std::string says;
};

TEST(Loop, BadRequestsAreRefusedBeforeAnythingRuns) {
  const fs::path dir = fresh_dir("loop_inputs");
  test::processes::allow_root();
  { std::ofstream(dir / "measured.yaml") << kMeasured; }
  {
    std::string bad = kMeasured;
    bad.replace(bad.find("{value: 3, unit: cycles}"), 24, "{value: 3}");
    std::ofstream(dir / "no_unit.yaml") << bad;
  }
  const std::string study = write_study(dir, "model", "packings: 2\n");
  const std::string grid = write_study(dir, "grid", "packings: 2\nfactors:\n  loading.frequency: [0.5, 1.0]\n");
  const std::string rate = write_study(dir, "rate", "packings: 2\nset:\n  material.contact.tangential: "
                                                    "\"{law: rate_friction, kappa: 1.0, mu: 0.5, a: 0.01}\"\n");
  const std::string m = (dir / "measured.yaml").string(), out = (dir / "loop.h5").string();
  const std::vector<Refusal> cases{
      {"a number without its unit", {"--measured", (dir / "no_unit.yaml").string(), "--study", study, "-o", out},
       "no_unit.yaml:23: key 'tests[2].outcomes.N_L'"},
      {"a study with its own conditions", {"--measured", m, "--study", grid, "-o", out},
       "remove its factors, conditions and sampling"},
      {"an unknown candidate", {"--measured", m, "--study", study, "--candidate", "viscosity", "-o", out},
       "unknown candidate 'viscosity' (valid: rate_friction, fluid_drag"},
      {"a prior without the null", {"--measured", m, "--study", study, "--prior", "rate_friction=0.01:0.02", "-o", out},
       "the range must hold the null value 0"},
      {"a prior not a range", {"--measured", m, "--study", study, "--prior", "rate_friction=0.02", "-o", out},
       "expected NAME=LO:HI"},
      {"a test the set does not hold", {"--measured", m, "--study", study, "--test", "c", "-o", out},
       "--test c is not a cyclic test with an N_L"},
      {"a candidate the base cannot carry", {"--measured", m, "--study", rate, "--candidate", "rate_friction", "-o", out},
       "candidate rate_friction needs the base's tangential law coulomb"},
      {"no lab outcomes", {"--measured", m, "--study", study, "--source", "model", "-o", out},
       "no cyclic test with an N_L of source model"},
      {"an offset without its sd", {"--measured", m, "--study", study, "--specimen-offset", "0.2", "-o", out},
       "--specimen-offset 0.2: expected MEAN:SD"},
  };
  for (const auto& c : cases) {
    const std::string log = (dir / "refused.log").string();
    EXPECT_EQ(run(liq("loop", c.args), log), 2) << c.what << ":\n" << read_file(log);
    EXPECT_NE(read_file(log).find(c.says), std::string::npos) << c.what << ":\n" << read_file(log);
    EXPECT_FALSE(fs::exists(dir / "loop.runs")) << c.what << ": a refused loop ran replicas";
    EXPECT_FALSE(fs::exists(dir / "loop.h5")) << c.what;
  }
  const std::vector<Refusal> synth{
      {"an effect without its value", {"--study", grid, "--effect", "rate_friction", "-o", (dir / "s.yaml").string()},
       "--effect rate_friction: expected NAME=VALUE"},
      {"an unknown effect", {"--study", grid, "--effect", "viscosity=1", "-o", (dir / "s.yaml").string()},
       "unknown candidate 'viscosity'"},
      {"a value not a number", {"--study", grid, "--effect", "fluid_drag=high", "-o", (dir / "s.yaml").string()},
       "VALUE must be a number (eta (Pa s))"},
  };
  for (const auto& c : synth) {
    const std::string log = (dir / "refused.log").string();
    EXPECT_EQ(run(liq("synth", c.args), log), 2) << c.what << ":\n" << read_file(log);
    EXPECT_NE(read_file(log).find(c.says), std::string::npos) << c.what << ":\n" << read_file(log);
    EXPECT_FALSE(fs::exists(dir / "s.replicas")) << c.what;
  }
}

}  // namespace
}  // namespace liq
