#pragma once
// Reads one YAML map with validation where it is read: every key is looked up through a
// typed accessor that knows its valid range; a wrong type, an out-of-range value or a missing
// required key is an error naming file, line, key and range; at the end, any key nobody asked
// for is an error that suggests the nearest valid key. The reader also writes what it read,
// defaults included, into a "resolved" tree: the replica file stores it beside the input.
// Nothing beyond src/io sees YAML.
#include <yaml-cpp/yaml.h>

#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace liq::io {

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // exclusive bounds
  std::string unit;
  std::string text() const;
  bool contains(double x) const;
};
// Helpers for the common ranges.
Range positive(std::string unit);                        // (0, inf)
Range non_negative(std::string unit);                    // [0, inf)
Range closed(double lo, double hi, std::string unit);    // [lo, hi]

class ConfigReader {
 public:
  // `file` names the source in messages; `path` is the key path of this map ("" for the root).
  ConfigReader(YAML::Node node, std::string file, std::string path, YAML::Node resolved);
  // Loads a file and applies `key.path=value` overrides (from `--set`, parsed as YAML) before
  // anything is read; messages about an overridden key say so. Throws ConfigError.
  static ConfigReader load(const std::string& file, const std::vector<std::string>& overrides = {});

  bool has(const std::string& key) const;
  double number(const std::string& key, const Range& range,
                std::optional<double> fallback = std::nullopt);
  long integer(const std::string& key, long lo, long hi, std::optional<long> fallback = std::nullopt);
  bool flag(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);
  std::vector<double> numbers(const std::string& key, const Range& range,
                              std::optional<std::vector<double>> fallback = std::nullopt);
  // A non-empty list of scalars, as written (a study factor's levels: numbers or words).
  std::vector<std::string> scalars(const std::string& key);
  // The keys of this map in file order (a study's factor names are its keys).
  std::vector<std::string> keys() const;
  // A nested map (empty if absent and optional).
  ConfigReader section(const std::string& key, bool required = false);
  // A list of [a, b] pairs (for sieve tables).
  std::vector<std::pair<double, double>> pairs(const std::string& key, const Range& first,
                                               const Range& second);
  // Marks a key as known without reading it here (read elsewhere).
  void accept(const std::string& key);
  // Every key of the map must have been read or accepted.
  void finish();

  const std::string& file() const { return file_; }
  std::string where(const std::string& key) const;  // "file:line: key 'a.b'"
  YAML::Node resolved() const { return resolved_; }
  YAML::Node node() const { return node_; }

 private:
  YAML::Node child(const std::string& key) const;
  std::string full(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void missing(const std::string& key, const std::string& message) const;

  YAML::Node node_;
  std::string file_, path_;
  YAML::Node resolved_;
  std::set<std::string> used_;
  std::shared_ptr<std::set<std::string>> overridden_;  // key paths set by --set
};

// Applies one `a.b.c=value` override to a YAML tree; returns the key path. Throws ConfigError.
std::string apply_override(YAML::Node root, const std::string& assignment);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace liq::io
