#pragma once
// How a contact law declares its parameters, so that one registry can validate any law's
// configuration (name, unit, valid range) without knowing the law. The io layer turns YAML
// into LawParams; nothing here sees YAML.
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace liq::dem {

// The four slots of a contact model, in evaluation order.
enum class Slot { normal, damping, tangential, rolling };

struct ParamInfo {
  std::string key;
  std::string unit;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double default_value = 0;
  bool required = false;
  std::string doc;
  // The physically plausible range, narrower than the valid one, that calibration and the loop
  // search; NaN for a parameter that is set, not estimated (e.g. a stiffness given by a test).
  double prior_lo = std::numeric_limits<double>::quiet_NaN();
  double prior_hi = std::numeric_limits<double>::quiet_NaN();
  bool has_prior() const { return prior_lo == prior_lo; }
};

struct OptionInfo {
  std::string key;
  std::vector<std::string> choices;  // first one is the default
  std::string doc;
};

struct LawParams {
  std::map<std::string, double> values;
  std::map<std::string, std::string> options;
};

// Reads a validated value (range and presence already checked by the registry).
inline double param(const LawParams& p, const std::string& key) { return p.values.at(key); }
inline const std::string& option(const LawParams& p, const std::string& key) {
  return p.options.at(key);
}

}  // namespace liq::dem
