#pragma once
// A study (DESIGN.md section 5): a base replica config, factors and how many packings per
// condition. Parsed from YAML by read_study_spec() with the same validation as replica
// configs (file, line, key, valid range); whether each factor names a real replica key is
// checked when the study is planned, replica by replica (src/ensemble/plan.cpp).
// Keys, units and ranges are listed in README.md.
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace liq::io {

// A full-grid factor: a replica key path and its levels as written (numbers or words).
struct Factor {
  std::string key;
  std::vector<std::string> levels;
  std::string where;  // "file:line: key 'factors.<key>'"
};

// A sampled parameter's distribution, truncated to [min, max] where given.
struct Distribution {
  std::string kind;  // "uniform" | "normal" | "lognormal"
  double a = 0, b = 0;  // uniform: min, max; normal: mean, sd; lognormal: median, sigma of ln
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

struct SampledParameter {
  std::string key;
  Distribution distribution;
  std::string where;
};

struct PrecisionSpec {
  bool enabled = false;
  double half_width = 0;  // target 95% CI half-width on ln N_L
  long pilot = 5;         // first-stage replicas per condition
  long max_replicas = 30; // cap per condition
};

struct StudySpec {
  std::string file, source_yaml;
  std::string name;
  long seed = 1;
  std::string base;        // replica config file, resolved against the study file
  std::string base_where;
  long packings = 1;       // replicas (packing seeds) per condition without a precision target
  std::vector<std::string> common;  // `key=value` applied to every replica (set:, liquefaction:)
  std::string common_where;
  // Explicit conditions (a list of key -> value maps, e.g. the paper's six tests), crossed with
  // the grid; a key one condition leaves out keeps the base config's value ("-" in tables).
  std::vector<std::vector<std::pair<std::string, std::string>>> listed;
  std::vector<std::string> listed_keys;  // union, in order of first appearance
  std::string listed_where;
  std::vector<Factor> factors;
  std::string design;      // "" (grid only) | "latin_hypercube" | "monte_carlo"
  long samples = 0;
  long sampling_seed = 0;
  std::vector<SampledParameter> parameters;
  std::string sampling_where;
  PrecisionSpec precision;
};

// Throws ConfigError naming file, line, key and valid range.
StudySpec read_study_spec(const std::string& file);

}  // namespace liq::io
