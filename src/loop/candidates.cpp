#include "loop/candidates.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "io/config_reader.hpp"

namespace liq::loop {
namespace {

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

const std::vector<Candidate>& candidate_library() {
  static const std::vector<Candidate> lib{
      {"rate_friction", "a (d mu / d ln v, -)", 0.0, -0.01, 0.02, false,
       "rate-dependent friction on the physical slip rate (tangential law rate_friction)"},
      {"fluid_drag", "eta (Pa s)", 0.0, 0.0, 1.3e-3, false, "the pore water's drag on each sphere (effect fluid_drag)"},
      {"partial_drainage", "k (m/s)", 0.0, 0.0, 6.5e-9, false,
       "drainage through the specimen's ends (drainage law partial)"},
      {"compressibility", "1/K_f (1/Pa)", 0.0, 0.0, 1.0 / 6e8, false,
       "a compressible pore fluid (drainage law compressible)"},
      {"hertz_mindlin", "on (1) / off (0)", 0.0, 0.0, 1.0, true,
       "Hertz-Mindlin contacts instead of the linear springs, G matched to their stiffness at sigma'_3c"},
  };
  return lib;
}

const Candidate& find_candidate(const std::string& name, const std::string& where) {
  std::string names;
  for (const auto& c : candidate_library()) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  throw io::ConfigError(where + ": unknown candidate '" + name + "' (valid: " + names + ")");
}

std::vector<std::string> candidate_overrides(const Candidate& c, double m, const std::string& resolved_yaml,
                                             const std::string& where) {
  const YAML::Node cfg = YAML::Load(resolved_yaml);
  // (a missing key of a const node is an invalid node, and indexing one throws: look before)
  auto child = [](const YAML::Node& n, const char* k) {
    return n && n.IsMap() && n[k] ? n[k] : YAML::Node(YAML::NodeType::Undefined);  // (false when missing)
  };
  const YAML::Node material = child(cfg, "material");
  const YAML::Node contact = child(material, "contact");
  if (c.name == "rate_friction") {
    YAML::Node t = YAML::Clone(child(contact, "tangential"));
    const std::string law = child(t, "law") ? t["law"].as<std::string>() : "none";
    if (law != "coulomb")
      throw io::ConfigError(where + ": candidate rate_friction needs the base's tangential law coulomb (it adds the "
                            "rate term to it), not '" + law + "'");
    t["law"] = "rate_friction";
    t["a"] = num(m);
    return {"material.contact.tangential=" + flow(t)};
  }
  if (c.name == "fluid_drag") {
    if (child(material, "effects") && material["effects"].size() > 0)
      throw io::ConfigError(where + ": candidate fluid_drag on a base whose material already has effects");
    return {"material.effects=[{effect: fluid_drag, eta: " + num(m) + "}]"};
  }
  if (c.name == "partial_drainage" || c.name == "compressibility") {
    const YAML::Node d = child(cfg, "drainage");
    const std::string law = child(d, "law") ? d["law"].as<std::string>() : "undrained";
    if (law != "undrained")
      throw io::ConfigError(where + ": candidate " + c.name + " needs an undrained base, not drainage law '" + law + "'");
    if (m == c.null_value) return {};
    if (c.name == "partial_drainage") return {"drainage={law: partial, permeability: " + num(m) + "}"};
    return {"drainage={law: compressible, K_f: " + num(1.0 / m) + "}"};
  }
  if (c.name == "hertz_mindlin") {
    const YAML::Node n = child(contact, "normal");
    if (!child(n, "law") || n["law"].as<std::string>() != "linear" || !child(n, "E_c"))
      throw io::ConfigError(where + ": candidate hertz_mindlin needs a linear normal law given by its modulus E_c");
    if (m == c.null_value) return {};
    // The Hertz tangent stiffness at the consolidated mean contact force equals the linear
    // springs' at G = 3.5e9 Pa for E_c = 1.5e8 Pa at sigma'_3c = 100 kPa (bench/effects/
    // hertz_mindlin.yaml); at one force, G scales as kn^1.5 / F^0.5, i.e. E_c^1.5 / sigma'^0.5
    // (the size cancels).
    const double E_c = n["E_c"].as<double>();
    const double sigma3 = cfg["consolidation"]["sigma3"].as<double>();
    const double G = 3.5e9 * std::pow(E_c / 1.5e8, 1.5) * std::sqrt(1e5 / sigma3);
    const double mu = contact["tangential"]["mu"] ? contact["tangential"]["mu"].as<double>() : 0.5;
    YAML::Node out(YAML::NodeType::Map);
    out["normal"]["law"] = "hertz";
    out["normal"]["G"] = num(G);
    out["normal"]["nu"] = "0.25";
    out["tangential"]["law"] = "mindlin";
    out["tangential"]["G"] = num(G);
    out["tangential"]["nu"] = "0.25";
    out["tangential"]["mu"] = num(mu);
    if (child(contact, "damping")) out["damping"] = contact["damping"];
    if (child(contact, "rolling")) out["rolling"] = contact["rolling"];
    return {"material.contact=" + flow(out)};
  }
  throw io::ConfigError(where + ": no overrides for candidate '" + c.name + "'");
}

std::vector<double> signature_magnitudes(const Candidate& c, long count) {
  if (c.discrete) return {c.prior_hi};
  const double far = std::fabs(c.prior_hi - c.null_value) >= std::fabs(c.prior_lo - c.null_value) ? c.prior_hi : c.prior_lo;
  const double other = far == c.prior_hi ? c.prior_lo : c.prior_hi;
  std::vector<double> out{far};
  if (count >= 2 && other != c.null_value) out.push_back(other);
  const long inner = count - long(out.size());
  for (long k = 1; k <= inner; ++k) out.push_back(c.null_value + (far - c.null_value) * double(k) / double(inner + 1));
  return out;
}

}  // namespace liq::loop
