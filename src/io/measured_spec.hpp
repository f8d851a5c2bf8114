#pragma once
// A measured data set (configs/measured/*.yaml; schema in README.md, "Measured data sets"): lab
// tests and another model's outputs, each number with its unit, provenance and source, encoded as
// published. Read with the replica configs' validation (file:line:key, unknown keys with a
// suggestion); whether the numbers agree with each other is loop/data_check's job, not the
// reader's: a data set that contradicts itself is valid input.
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace liq::io {

// One published number (or range) in SI units: Pa, Hz, m, 1/s, N/m, kg/m^3, degrees, cycles;
// percentages as fractions.
struct Quantity {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double value = kNone;             // a single number; NaN when a range is given
  double min = kNone, max = kNone;  // a published range ("0.94-0.97")
  double written = kNone;           // the number as written, in `unit` (a range: its min)
  double resolution = 0;            // its last written digit in SI (3.5 %: 0.001; 3e8: 1e8)
  std::string unit;                 // as written
  std::string text;                 // the number as written ("1.0", "3e8"; a range "0.94-0.97")
  double sd = kNone;                // standard uncertainty (SI), where published
  double sigma_ln = kNone;          // uncertainty of ln(value), where given
  std::string provenance;           // table, row, column or section
  std::string source;               // "lab" (a measurement), "model" (another model's output) or
                                    // "synthetic" (made by `liq synth` for the loop's proofs)
  std::string criterion;            // N_L only: the liquefaction criterion, "" = not stated
  std::string note;
  std::string where;  // "file:line: key '...'"
  bool is_range() const { return std::isnan(value) && !std::isnan(min); }
  double central() const { return is_range() ? 0.5 * (min + max) : value; }
};

// A test's conditions: numbers (sigma3c, q_s, sigma_d, f, Dr, strain_rate, diameter, height,
// particles) and words (waveform, drainage, specimen, volume: constant for a constant-volume
// undrained method).
struct Conditions {
  std::map<std::string, Quantity> numbers;
  std::map<std::string, std::string> words;
};

// A row of the set's test plan (the seed paper's Table 2): conditions without outcomes.
struct PlanRow {
  long number = 0;
  std::string label, where;
  Conditions conditions;
};

struct MeasuredTest {
  std::string id, label;     // label: the row's label as published
  std::string test;          // "cyclic" | "monotonic_cu"
  std::string source;        // "lab" | "model" | "synthetic"
  std::string provenance, where;
  long plan_row = 0;         // conditions not given here come from this plan row (0: none)
  Conditions conditions;     // after the plan row's were filled in
  std::vector<std::string> given;  // the condition keys this entry states itself
  std::map<std::string, Quantity> outcomes;
  std::vector<std::pair<double, double>> q_eps_curve;  // (axial strain, q in Pa), where published
};

// Another model's parameter as published (the seed paper's Table 4 and text).
struct ModelParameter {
  std::string name;
  Quantity quantity;
};

// A statement of the source about its own numbers, checked by loop/data_check.
struct Claim {
  std::string kind;  // trend | range | max | relative_difference | mean_relative_difference |
                     // studied_range | order | porosity_trend
  std::string quantity, with, direction;  // trend: `quantity` rises/falls with condition `with`
  std::string of, against;                // relative_difference: (of - against) / against
  bool absolute = false;                  // the source gives |relative difference|
  std::vector<std::pair<std::string, std::string>> pairs;  // mean_relative_difference: (of, against)
  std::string greater, lesser;            // order: outcome `greater` > outcome `lesser`
  std::string condition;                  // studied_range
  // porosity_trend: `direction` of the porosity of `tests` during their cyclic loading
  std::vector<std::string> tests;         // the tests the claim is about
  Quantity value, min, max;
  std::string text, provenance, note, where;  // note: where the encoding is a reading of the text
};

struct MeasuredSet {
  std::string file, name, reference;
  Quantity sigma_lnN;  // lab scatter of ln N_L where an outcome gives none
  std::map<std::string, Quantity> material, assumptions;
  std::vector<PlanRow> plan;
  std::vector<MeasuredTest> tests;
  std::vector<ModelParameter> parameters;
  std::vector<Claim> claims;
  const MeasuredTest* find(const std::string& id) const;
};

// Throws ConfigError naming file, line and key.
MeasuredSet read_measured_set(const std::string& file);

}  // namespace liq::io
