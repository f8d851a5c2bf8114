#include "io/study_spec.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/config_reader.hpp"

namespace liq::io {
namespace {
namespace fs = std::filesystem;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A sampled parameter: {distribution: uniform, min, max} | {normal, mean, sd[, min, max]} |
// {lognormal, median, sigma[, min, max]}.
Distribution read_distribution(ConfigReader& r) {
  Distribution d;
  const double inf = std::numeric_limits<double>::infinity();
  d.kind = r.choice("distribution", {"uniform", "normal", "lognormal"});
  if (d.kind == "uniform") {
    d.a = d.min = r.number("min", {});
    d.b = d.max = r.number("max", {d.a, inf, true, true, "(above min)"});
  } else {
    if (d.kind == "normal") {
      d.a = r.number("mean", {});
      d.b = r.number("sd", positive(""));
      d.min = r.number("min", {}, -inf);
    } else {
      d.a = r.number("median", positive(""));
      d.b = r.number("sigma", positive("(of ln)"));
      d.min = r.number("min", non_negative(""), 0.0);
    }
    d.max = r.number("max", {d.min, inf, true, false, "(above min)"}, inf);
  }
  r.finish();
  return d;
}

}  // namespace

StudySpec read_study_spec(const std::string& file) {
  ConfigReader r = ConfigReader::load(file);
  StudySpec s;
  s.file = file;
  s.source_yaml = read_text(file);
  s.name = r.text("name", fs::path(file).stem().string());
  s.seed = r.integer("seed", 0, (1L << 62), 1);
  {
    const std::string base = r.text("base");
    s.base_where = r.where("base");
    s.base = fs::path(base).is_absolute() ? base
                                          : (fs::path(file).parent_path() / base).lexically_normal().string();
    if (!fs::exists(s.base)) throw ConfigError(s.base_where + ": replica config not found: " + s.base);
  }
  s.packings = r.integer("packings", 1, 100000, 1);

  std::set<std::string> seen;  // a key may be varied one way only
  {
    ConfigReader set = r.section("set");
    s.common_where = r.where("set");
    for (const std::string& k : set.keys()) {
      const std::string v = set.text(k);
      s.common.push_back(k + "=" + v);
      seen.insert(k);
    }
    set.finish();
  }
  {
    ConfigReader q = r.section("liquefaction");  // the criterion set, as the replica's keys
    for (const std::string& k : q.keys()) {
      s.common.push_back("liquefaction." + k + "=" + q.text(k));
      seen.insert("liquefaction." + k);
    }
    q.finish();
  }
  if (r.has("conditions")) {
    s.listed_where = r.where("conditions");
    const YAML::Node list = r.node()["conditions"];
    r.accept("conditions");
    if (!list.IsSequence() || list.size() == 0)
      throw ConfigError(s.listed_where + ": must be a non-empty list of maps (key.path: value)");
    std::set<std::string> keys;
    for (std::size_t i = 0; i < list.size(); ++i) {
      ConfigReader item(list[i], file, "conditions[" + std::to_string(i + 1) + "]", YAML::Node(YAML::NodeType::Map));
      std::vector<std::pair<std::string, std::string>> c;
      for (const std::string& k : item.keys()) {
        if (seen.count(k)) throw ConfigError(item.where(k) + ": is also set for every replica under 'set'");
        c.emplace_back(k, item.text(k));
        if (keys.insert(k).second) s.listed_keys.push_back(k);
      }
      item.finish();
      s.listed.push_back(c);
    }
    for (const auto& k : s.listed_keys) seen.insert(k);
  }
  {
    ConfigReader f = r.section("factors");
    for (const std::string& k : f.keys()) {
      Factor fac;
      fac.key = k;
      fac.where = f.where(k);
      if (seen.count(k)) throw ConfigError(fac.where + ": is also set under 'set' or 'conditions'");
      fac.levels = f.scalars(k);
      std::set<std::string> distinct(fac.levels.begin(), fac.levels.end());
      if (distinct.size() != fac.levels.size())
        throw ConfigError(fac.where + ": repeats a level (each level once)");
      seen.insert(k);
      s.factors.push_back(fac);
    }
    f.finish();
  }
  if (r.has("sampling")) {
    ConfigReader x = r.section("sampling");
    s.sampling_where = r.where("sampling");
    s.design = x.choice("design", {"latin_hypercube", "monte_carlo"});
    s.samples = x.integer("samples", 1, 100000);
    s.sampling_seed = x.integer("seed", 0, (1L << 62), s.seed);
    ConfigReader p = x.section("parameters", true);
    for (const std::string& k : p.keys()) {
      SampledParameter sp;
      sp.key = k;
      sp.where = p.where(k);
      if (seen.count(k)) throw ConfigError(sp.where + ": is already a grid factor or set for every replica");
      ConfigReader d = p.section(k, true);
      sp.distribution = read_distribution(d);
      seen.insert(k);
      s.parameters.push_back(sp);
    }
    if (s.parameters.empty())
      throw ConfigError(x.where("parameters") + ": a sampling design needs at least one parameter");
    p.finish();
    x.finish();
  }
  if (r.has("precision")) {
    ConfigReader x = r.section("precision");
    auto& p = s.precision;
    p.enabled = true;
    p.half_width = x.number("half_width", {0.0, 10.0, true, false, "(95% half-width on ln N_L)"});
    p.pilot = x.integer("pilot", 2, 1000, 5);
    p.max_replicas = x.integer("max_replicas", p.pilot, 100000, std::max(30L, p.pilot));
    x.finish();
    if (r.has("packings"))
      throw ConfigError(r.where("packings") + ": a precision target decides the replica count; give "
                        "precision.pilot and precision.max_replicas instead");
  }
  r.accept("cache_dir");
  s.common_where = s.common_where.empty() ? file : s.common_where;
  if (r.has("cache_dir")) s.common.push_back("cache_dir=" + r.text("cache_dir"));
  r.finish();
  return s;
}

}  // namespace liq::io
