#include "io/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace liq::io {
namespace {
std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

std::string Range::text() const {
  std::ostringstream s;
  s << (min_open ? "(" : "[") << number_text(min) << ", " << number_text(max)
    << (max_open ? ")" : "]");
  if (!unit.empty()) s << " " << unit;
  return s.str();
}

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (min_open ? !(x > min) : !(x >= min)) return false;
  if (max_open ? !(x < max) : !(x <= max)) return false;
  return true;
}

Range positive(std::string unit) {
  return {0.0, std::numeric_limits<double>::infinity(), true, true, std::move(unit)};
}
Range non_negative(std::string unit) {
  return {0.0, std::numeric_limits<double>::infinity(), false, true, std::move(unit)};
}
Range closed(double lo, double hi, std::string unit) { return {lo, hi, false, false, std::move(unit)}; }

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

ConfigReader::ConfigReader(YAML::Node node, std::string file, std::string path, YAML::Node resolved)
    : node_(node), file_(std::move(file)), path_(std::move(path)), resolved_(resolved) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw ConfigError(file_ + ":" + std::to_string(node_.Mark().line + 1) + ": " +
                      (path_.empty() ? std::string("the file") : "key '" + path_ + "'") +
                      " must be a map of keys");
}

ConfigReader ConfigReader::load(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    YAML::Node root = YAML::LoadFile(file);
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    auto set = std::make_shared<std::set<std::string>>();
    for (const auto& o : overrides) set->insert(apply_override(root, o));
    ConfigReader r(root, file, "", YAML::Node(YAML::NodeType::Map));
    r.overridden_ = set;
    return r;
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax: " + e.msg);
  }
}

YAML::Node ConfigReader::child(const std::string& key) const {
  const YAML::Node& n = node_;  // const: looking up must not insert the key
  if (!n || !n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return n[key];
}

bool ConfigReader::has(const std::string& key) const {
  const YAML::Node c = child(key);
  return c.IsDefined() && !c.IsNull();
}

std::string ConfigReader::full(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigReader::where(const std::string& key) const {
  if (overridden_ && overridden_->count(full(key)))
    return file_ + " (--set " + full(key) + "): key '" + full(key) + "'";
  const YAML::Node c = child(key);
  const YAML::Mark m = c.IsDefined() ? c.Mark() : node_.Mark();
  return file_ + ":" + std::to_string(std::max(m.line, 0) + 1) + ": key '" + full(key) + "'";
}

void ConfigReader::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(where(key) + " " + message);
}

double ConfigReader::number(const std::string& key, const Range& range,
                            std::optional<double> fallback) {
  used_.insert(key);
  double x;
  if (!has(key)) {
    if (!fallback) missing(key, "is required, range " + range.text());
    x = *fallback;
  } else {
    const YAML::Node c = child(key);
    if (!c.IsScalar()) fail(key, "must be a number, range " + range.text());
    try {
      x = c.as<double>();
    } catch (const YAML::BadConversion&) {
      fail(key, "= '" + c.Scalar() + "' is not a number, range " + range.text());
    }
    if (!range.contains(x)) fail(key, "= " + number_text(x) + " is outside " + range.text());
  }
  resolved_[key] = x;
  return x;
}

long ConfigReader::integer(const std::string& key, long lo, long hi, std::optional<long> fallback) {
  used_.insert(key);
  long x;
  const std::string range = "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!has(key)) {
    if (!fallback) missing(key, "is required, " + range);
    x = *fallback;
  } else {
    const YAML::Node c = child(key);
    double d = 0;
    try {
      if (!c.IsScalar()) throw YAML::BadConversion(c.Mark());
      d = c.as<double>();
    } catch (const YAML::BadConversion&) {
      fail(key, "must be an " + range);
    }
    if (d != std::floor(d) || d < double(lo) || d > double(hi))
      fail(key, "= " + number_text(d) + " is not an " + range);
    x = long(d);
  }
  resolved_[key] = x;
  return x;
}

bool ConfigReader::flag(const std::string& key, std::optional<bool> fallback) {
  used_.insert(key);
  bool x;
  if (!has(key)) {
    if (!fallback) missing(key, "is required (true or false)");
    x = *fallback;
  } else {
    try {
      x = child(key).as<bool>();
    } catch (const YAML::BadConversion&) {
      fail(key, "must be true or false");
    }
  }
  resolved_[key] = x;
  return x;
}

std::string ConfigReader::text(const std::string& key, std::optional<std::string> fallback) {
  used_.insert(key);
  std::string x;
  if (!has(key)) {
    if (!fallback) missing(key, "is required (text)");
    x = *fallback;
  } else {
    const YAML::Node c = child(key);
    if (!c.IsScalar()) fail(key, "must be text");
    x = c.Scalar();
  }
  resolved_[key] = x;
  return x;
}

std::string ConfigReader::choice(const std::string& key, const std::vector<std::string>& choices,
                                 std::optional<std::string> fallback) {
  std::string all;
  for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
  if (has(key) && !child(key).IsScalar()) fail(key, "must be one of: " + all);
  const std::string x = text(key, fallback);
  if (std::find(choices.begin(), choices.end(), x) == choices.end())
    fail(key, "= '" + x + "' is not one of: " + all);
  return x;
}

std::vector<double> ConfigReader::numbers(const std::string& key, const Range& range,
                                          std::optional<std::vector<double>> fallback) {
  used_.insert(key);
  std::vector<double> out;
  if (!has(key)) {
    if (!fallback) missing(key, "is required (a list of numbers in " + range.text() + ")");
    out = *fallback;
  } else {
    const YAML::Node c = child(key);
    if (!c.IsSequence()) fail(key, "must be a list of numbers in " + range.text());
    for (std::size_t i = 0; i < c.size(); ++i) {
      double x = 0;
      try {
        x = c[i].as<double>();
      } catch (const YAML::BadConversion&) {
        fail(key, "item " + std::to_string(i + 1) + " is not a number");
      }
      if (!range.contains(x))
        fail(key, "item " + std::to_string(i + 1) + " = " + number_text(x) + " is outside " +
                      range.text());
      out.push_back(x);
    }
  }
  YAML::Node r(YAML::NodeType::Sequence);
  for (double x : out) r.push_back(x);
  resolved_[key] = r;
  return out;
}

std::vector<std::string> ConfigReader::scalars(const std::string& key) {
  used_.insert(key);
  const YAML::Node c = child(key);
  if (!has(key)) missing(key, "is required (a list of values)");
  if (!c.IsSequence()) fail(key, "must be a list of values, e.g. [a, b]");
  if (c.size() == 0) fail(key, "is an empty list: give at least one value");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].IsScalar()) fail(key, "item " + std::to_string(i + 1) + " must be a single value");
    out.push_back(c[i].Scalar());
  }
  resolved_[key] = c;
  return out;
}

std::vector<std::string> ConfigReader::keys() const {
  std::vector<std::string> out;
  const YAML::Node& n = node_;
  if (n && n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

std::vector<std::pair<double, double>> ConfigReader::pairs(const std::string& key,
                                                            const Range& first,
                                                            const Range& second) {
  used_.insert(key);
  const YAML::Node c = child(key);
  if (!c.IsSequence() || c.size() == 0) fail(key, "must be a list of [a, b] pairs");
  std::vector<std::pair<double, double>> out;
  YAML::Node r(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string item = "item " + std::to_string(i + 1);
    if (!c[i].IsSequence() || c[i].size() != 2) fail(key, item + " must be a pair [a, b]");
    double a = 0, b = 0;
    try {
      a = c[i][0].as<double>();
      b = c[i][1].as<double>();
    } catch (const YAML::BadConversion&) {
      fail(key, item + " must hold two numbers");
    }
    if (!first.contains(a)) fail(key, item + ": " + number_text(a) + " is outside " + first.text());
    if (!second.contains(b))
      fail(key, item + ": " + number_text(b) + " is outside " + second.text());
    out.emplace_back(a, b);
    YAML::Node pr(YAML::NodeType::Sequence);
    pr.push_back(a);
    pr.push_back(b);
    r.push_back(pr);
  }
  resolved_[key] = r;
  return out;
}

ConfigReader ConfigReader::section(const std::string& key, bool required) {
  used_.insert(key);
  if (!has(key) && required) missing(key, "is required (a map of keys)");
  // An absent key is a "zombie" node in yaml-cpp: never copy or assign it, use a fresh map.
  YAML::Node c = has(key) ? child(key) : YAML::Node(YAML::NodeType::Map);
  if (!c.IsMap()) fail(key, "must be a map of keys");
  resolved_[key] = YAML::Node(YAML::NodeType::Map);
  ConfigReader r(c, file_, full(key), resolved_[key]);
  r.overridden_ = overridden_;
  return r;
}

void ConfigReader::accept(const std::string& key) { used_.insert(key); }

void ConfigReader::missing(const std::string& key, const std::string& message) const {
  // A required key is often only misspelt: point at the misspelling, it is the real error.
  if (node_ && node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (has(k) && !used_.count(k) && k != key &&
          edit_distance(k, key) <= std::max<std::size_t>(2, key.size() / 3))
        throw ConfigError(file_ + ":" + std::to_string(std::max(it->first.Mark().line, 0) + 1) +
                          ": unknown key '" + full(k) + "'; did you mean '" + key + "'? ('" +
                          full(key) + "' " + message + ")");
    }
  fail(key, message);
}

void ConfigReader::finish() {
  const YAML::Node& n = node_;
  if (!n || !n.IsMap()) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_.count(key)) continue;
    std::string best;
    std::size_t best_d = 1000;
    for (const auto& k : used_) {
      const std::size_t d = edit_distance(key, k);
      if (d < best_d) best_d = d, best = k;
    }
    std::string valid;
    for (const auto& k : used_) valid += (valid.empty() ? "" : ", ") + k;
    const bool set = overridden_ && overridden_->count(full(key));
    const std::string at =
        set ? file_ + " (--set " + full(key) + "): "
            : file_ + ":" + std::to_string(std::max(it->first.Mark().line, 0) + 1) + ": ";
    std::string msg = at + "unknown key '" + full(key) + "'";
    if (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3))
      msg += "; did you mean '" + best + "'?";
    msg += " (valid here: " + valid + ")";
    throw ConfigError(msg);
  }
}

std::string apply_override(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw ConfigError("--set '" + assignment + "': empty key in the path");
    keys.push_back(k);
  }
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
    if (!next.IsMap())
      throw ConfigError("--set '" + assignment + "': '" + keys[i] + "' is not a map");
    chain.back()[keys[i]] = next;
    chain.push_back(next);
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("--set '" + assignment + "': value is not YAML: " + e.msg);
  }
  chain.back()[keys.back()] = parsed;
  return path;
}

}  // namespace liq::io
