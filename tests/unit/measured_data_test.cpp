// Measured data sets (issue 14, items 2-3): the schema's errors name file, line and key; the
// consistency checks find each inconsistency of the seed paper that the issue lists, and pass
// what the paper gets right (its relative errors, its frequency trend); the two closed forms the
// checks use against hand-derived values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/config_reader.hpp"
#include "io/measured_spec.hpp"
#include "loop/data_check.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;

const std::string kSeed = std::string(LIQ_SOURCE_DIR) + "/configs/measured/seed_paper.yaml";

const std::vector<loop::Finding>& seed_findings() {
  static const auto f = loop::check_measured_set(io::read_measured_set(kSeed));
  return f;
}

// The findings of one check whose message holds every one of `words`.
std::vector<loop::Finding> find(const std::string& check, const std::vector<std::string>& words) {
  std::vector<loop::Finding> out;
  for (const auto& f : seed_findings()) {
    bool all = f.check == check;
    for (const auto& w : words) all = all && f.message.find(w) != std::string::npos;
    if (all) out.push_back(f);
  }
  return out;
}

void expect_verdict(const std::string& check, const std::vector<std::string>& words, const std::string& verdict) {
  const auto f = find(check, words);
  ASSERT_EQ(f.size(), 1u) << check << " with '" << (words.empty() ? "" : words[0]) << "': " << f.size() << " findings";
  EXPECT_EQ(f[0].verdict, verdict) << f[0].message;
  EXPECT_FALSE(f[0].where.empty());
}

TEST(SeedPaper, ReadsAsPublished) {
  const io::MeasuredSet s = io::read_measured_set(kSeed);
  EXPECT_EQ(s.plan.size(), 6u);
  EXPECT_EQ(s.tests.size(), 18u);
  const io::MeasuredTest* cu = s.find("cu_lab");
  ASSERT_NE(cu, nullptr);
  EXPECT_DOUBLE_EQ(cu->outcomes.at("peak_q").value, 285e3);           // kPa -> Pa
  EXPECT_DOUBLE_EQ(cu->outcomes.at("initial_modulus").value, 98e6);   // MPa -> Pa
  EXPECT_DOUBLE_EQ(cu->conditions.numbers.at("Dr").value, 0.30);      // % -> fraction
  EXPECT_EQ(cu->outcomes.at("peak_q").provenance, "Table 3, Peak strength, Test Value");
  // A row that names its plan row inherits the conditions it does not state.
  const io::MeasuredTest* s41 = s.find("s41_f25");
  ASSERT_NE(s41, nullptr);
  EXPECT_DOUBLE_EQ(s41->conditions.numbers.at("f").value, 2.5);
  EXPECT_DOUBLE_EQ(s41->conditions.numbers.at("sigma_d").value, 15e3);
  EXPECT_EQ(s41->conditions.words.at("waveform"), "biased_sine");
  EXPECT_EQ(s.sigma_lnN.value, 0.3);
}

// Each inconsistency of issue 14, item 3, and those a review of the paper added.
TEST(SeedPaper, ListsEveryInconsistencyTheIssueNames) {
  // Table 5's two rows with one label and different outcomes (1.2 sd apart if they were replicates).
  expect_verdict("same_label", {"σd = 20 kPa, f = 0.5 Hz", "103", "170", "lab ln ratio 0.501 = 1.18 sd"}, "inconsistent");
  // Its labels against Table 2's conditions (sigma_d 10 and 20 kPa were run at 1 Hz).
  expect_verdict("not_in_plan", {"σd = 10 kPa, f = 0.5 Hz", "row 1 (f 1 Hz"}, "inconsistent");
  expect_verdict("not_in_plan", {"σd = 20 kPa, f = 0.5 Hz", "row 3 (f 1 Hz"}, "inconsistent");
  // Section 4.1's model counts 65/170/103 against its own "greater dynamic stress ... accelerates".
  expect_verdict("trend", {"65 cycles, 170 cycles, 103 cycles"}, "inconsistent");
  // ... and its "the higher the ... frequency, the faster the accumulation" against 59/170/425.
  expect_verdict("trend", {"the faster the accumulation rate", "425 cycles"}, "inconsistent");
  // 59 (and 103, 170, 13) a lab count in Table 5 and a model count in section 4.1.
  for (const char* n : {"N_L 59 cycles", "N_L 103 cycles", "N_L 170 cycles", "N_L 13 cycles"})
    expect_verdict("lab_and_model", {n, "lab count in Table 5", "model count in section 4.1"}, "inconsistent");
  // 65: the model's count at sigma_d 10 kPa, 0.5 Hz in Table 5 and at plan row 1 (1 Hz) in 4.1.
  expect_verdict("same_count", {"model N_L 65 cycles", "differ in f"}, "inconsistent");
  // Table 3's simulated pore pressure 1.0 (0 % error) against Table 5's <= 0.99.
  expect_verdict("max", {"Simulated Value 1.0", "reach 0.99"}, "as rounded");
  expect_verdict("mean_relative_difference", {"Relative Error (%) 0", "mean -3.76 %"}, "inconsistent");
  // "3.5% average underestimation": Table 5's values give 3.76 %, but 2.77-4.73 % within their
  // rounding to 0.01, so the text is consistent with them as rounded.
  expect_verdict("mean_relative_difference", {"underestimation of 3.5%", "mean -3.76 %", "-4.73 to -2.77 %"},
                 "as rounded");
  // A peak ru of 1.02 > 1 (and 1.01): beyond any rounding, a measuring matter.
  expect_verdict("ru_above_one", {"peak ru 1.02"}, "implausible");
  expect_verdict("ru_above_one", {"peak ru 1.01"}, "implausible");
  // The lab's N_L criterion never stated (nor the model's).
  expect_verdict("criterion_missing", {"the lab N_L criterion", "4 counts"}, "not stated");
  expect_verdict("criterion_missing", {"the model N_L criterion"}, "not stated");
  // The conclusions' 5-40 Hz and 10-200 kPa that the body never used.
  expect_verdict("studied_range", {"f 5 Hz-40 Hz", "0.5-2.5 Hz"}, "inconsistent");
  expect_verdict("studied_range", {"sigma_d 10 kPa-200 kPa", "10-60 kPa"}, "inconsistent");
  // Z > Zm (the conclusions' numbers) is impossible at Z >= 1; the two claims contradict each other.
  expect_verdict("order", {"section 4.2", "gives Zm 3.8, Z 4.2", "Z > Zm is impossible"}, "inconsistent");
  expect_verdict("order", {"says Zm > Z", "says Z > Zm"}, "inconsistent");
  // Ru >= 0.98 under a one-way wave: the three lab train rows, and the model's 0.95 at q_min 20 kPa.
  expect_verdict("one_way_ru", {"peak ru 0.99", "q_s - sigma_d = 20 kPa", "M 2.61"}, "implausible");
  expect_verdict("one_way_ru", {"peak ru 1.01", "more than any friction angle gives"}, "implausible");
  expect_verdict("one_way_ru", {"peak ru 0.98"}, "implausible");
  expect_verdict("one_way_ru", {"(model): peak ru 0.95"}, "implausible");
  // Table 4's kn against Table 3's (undrained, E_u = 3 G) modulus.
  expect_verdict("stiffness_scale", {"kn 3e8 N/m", "undrained initial modulus 92 MPa", "at most 1.96 m"},
                 "inconsistent");
  // Friction 1.7 in the text against 0.5 in Table 4.
  expect_verdict("parameter_conflict", {"friction: 0.5", "1.7"}, "inconsistent");
  // Section 5's 18 % softer skeleton against Table 3's 6.1 %.
  expect_verdict("relative_difference", {"18% reduction", "-6.12 %"}, "inconsistent");
  // A porosity that falls in tests run at constant volume.
  expect_verdict("porosity_trend", {"constant volume", "t5_model_1"}, "inconsistent");
}

// What the paper gets right is not flagged: the checks are not a list of accusations.
TEST(SeedPaper, PassesWhatTheNumbersSupport) {
  expect_verdict("relative_difference", {"Relative Error (%) 4.6", "4.56 %"}, "holds");
  expect_verdict("relative_difference", {"Relative Error (%) 6.1"}, "holds");
  expect_verdict("relative_difference", {"+10.2%"}, "holds");
  expect_verdict("relative_difference", {"−15.4%"}, "holds");
  expect_verdict("relative_difference", {"620%"}, "holds");
  expect_verdict("trend", {"rises with f", "59 cycles, 170 cycles, 425 cycles"}, "holds");
  expect_verdict("parameter_conflict", {"local_damping"}, "holds");
  // Within its rounding: the lab range 0.99-1.02 against Table 5's 0.98 (0.985 both ways).
  expect_verdict("range", {"0.99–1.02"}, "as rounded");
}

// The ru a one-way wave allows: ru_max = 1 - q_min (1/M - 1/3) / sigma'_3c.
TEST(DataCheck, OneWayRuBound) {
  // By hand at phi 40 deg: sin 40 = 0.642788, M = 3.856726 / 2.357212 = 1.636143,
  // 1/M - 1/3 = 0.277860; at q_min 20 kPa and sigma'_3c 100 kPa, ru_max = 1 - 0.2 * 0.277860 =
  // 0.944428 (six digits by hand, hence the tolerance).
  EXPECT_NEAR(loop::max_ru_one_way(20e3, 100e3, 40), 0.944428, 2e-6);
  // M = 3 at phi 90 deg: p' = q/3 and ru 1 is reachable at any q_min; q_min 0: a two-way wave.
  EXPECT_NEAR(loop::max_ru_one_way(20e3, 100e3, 90), 1.0, 1e-12);
  EXPECT_NEAR(loop::max_ru_one_way(0, 100e3, 30), 1.0, 1e-12);
}

// The affine radius: K = Z phi kn / (6 pi R), G = Z phi (2 kn + 3 ks) / (20 pi R); Poisson's
// ratio (kn - ks) / (4 kn + ks), which is 1/4 for central forces (ks = 0) and 0 for ks = kn (the
// affine limits of Bathurst & Rothenburg 1988); drained E = 3 K (1 - 2 nu), undrained E_u = 3 G.
TEST(DataCheck, AffineRadius) {
  const double kn = 1e6, Z = 6, phi = 0.6, E = 1e7;
  const double K_R = Z * phi * kn / (6 * std::numbers::pi);  // K * R
  // ks = kn: E = 3 K, so R = 3 (K R) / E; G = 1.5 K (nu = 0), so undrained R = 4.5 (K R) / E.
  EXPECT_NEAR(loop::affine_radius_for_modulus(kn, kn, Z, phi, E, false), 3 * K_R / E, 1e-12);
  EXPECT_NEAR(loop::affine_radius_for_modulus(kn, kn, Z, phi, E, true), 4.5 * K_R / E, 1e-12);
  // ks = 0: nu = 1/4, E = 3 K / 2; G = 0.6 K, E_u = 1.8 K.
  EXPECT_NEAR(loop::affine_radius_for_modulus(kn, 0, Z, phi, E, false), 1.5 * K_R / E, 1e-12);
  EXPECT_NEAR(loop::affine_radius_for_modulus(kn, 0, Z, phi, E, true), 1.8 * K_R / E, 1e-12);
}

// Bad measured files: each error names the file, the line and the key.
class BadMeasuredFile : public ::testing::Test {
 protected:
  std::string write(const std::string& body) {
    const fs::path dir = fs::temp_directory_path() / "liq-measured-test";
    fs::create_directories(dir);
    const fs::path p = dir / "bad.yaml";
    std::ofstream(p) << "name: bad\nreference: test\n" << body;
    return p.string();
  }
  std::string error(const std::string& body) {
    const std::string f = write(body);
    try {
      io::read_measured_set(f);
    } catch (const io::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  const std::string test_head =
      "tests:\n"
      "  - id: a\n"
      "    test: cyclic\n"
      "    source: lab\n"
      "    provenance: Table 1\n";
};

TEST_F(BadMeasuredFile, UnknownConditionSuggestsTheKnownOne) {
  const std::string e = error(test_head + "    conditions:\n      sigma_3c: {value: 100, unit: kPa}\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'tests[1].conditions.sigma_3c'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'sigma3c'"), std::string::npos) << e;
}

TEST_F(BadMeasuredFile, NumberWithoutUnit) {
  const std::string e = error(test_head + "    outcomes:\n      N_L: {value: 59}\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'tests[1].outcomes.N_L' has no unit"), std::string::npos) << e;
  EXPECT_NE(e.find("cycles"), std::string::npos) << e;
}

TEST_F(BadMeasuredFile, BareNumber) {
  const std::string e = error(test_head + "    outcomes:\n      N_L: 59\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'tests[1].outcomes.N_L' must be a map {value"), std::string::npos) << e;
}

TEST_F(BadMeasuredFile, NumberWithoutProvenance) {
  const std::string e = error(
      "tests:\n  - id: a\n    test: cyclic\n    source: lab\n    outcomes:\n      N_L: {value: 59, unit: cycles}\n");
  EXPECT_NE(e.find("bad.yaml:8: key 'tests[1].outcomes.N_L' has no provenance"), std::string::npos) << e;
}

TEST_F(BadMeasuredFile, UnitOfAnotherQuantity) {
  const std::string e = error(test_head + "    conditions:\n      f: {value: 1, unit: kPa}\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'tests[1].conditions.f.unit' = 'kPa' is not a unit of a frequency (Hz)"),
            std::string::npos)
      << e;
}

TEST_F(BadMeasuredFile, ValueOutsideItsRange) {
  const std::string e = error(test_head + "    conditions:\n      Dr: {value: 130, unit: \"%\"}\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'tests[1].conditions.Dr.value' = 130 % is outside [0, 100] %"),
            std::string::npos)
      << e;
}

TEST_F(BadMeasuredFile, ClaimNamingAMissingTest) {
  const std::string e = error(test_head +
                              "claims:\n  - claim: trend\n    provenance: s\n    quantity: N_L\n    with: f\n"
                              "    direction: increasing\n    tests: [a, b]\n");
  EXPECT_NE(e.find("bad.yaml:9: key 'claims[1].claim': names test 'b'"), std::string::npos) << e;
}

TEST_F(BadMeasuredFile, UnknownTopLevelKey) {
  const std::string e = error("test:\n  - id: a\n");
  EXPECT_NE(e.find("bad.yaml:3: unknown key 'test'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'tests'"), std::string::npos) << e;
}

}  // namespace
}  // namespace liq
