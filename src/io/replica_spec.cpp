#include "io/replica_spec.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/effect.hpp"
#include "dem/error.hpp"
#include "io/config_reader.hpp"
#include "io/drainage_laws.hpp"

namespace liq::io {
namespace {
namespace fs = std::filesystem;

std::string resolve_path(const std::string& base_file, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_file).parent_path() / path).lexically_normal().string();
}

// One slot of a contact model: `law: <name>` plus the law's own parameters, validated against
// the law's declaration in the engine's registry (unit and range per key).
dem::LawSpec read_law(ConfigReader& parent, const std::string& key, dem::Slot slot,
                      const std::string& fallback) {
  ConfigReader r = parent.section(key);
  std::vector<std::string> names;
  for (const auto& e : dem::registered_laws())
    if (e.slot == slot) names.push_back(e.name);
  dem::LawSpec spec;
  spec.name = r.choice("law", names, fallback);
  const dem::LawEntry* law = dem::find_law(slot, spec.name);
  for (const auto& p : law->params) {
    r.accept(p.key);              // a valid key here, for the unknown-key suggestion
    if (!r.has(p.key)) continue;  // the law's default, checked by the engine
    spec.params.values[p.key] = r.number(p.key, closed(p.min, p.max, p.unit));
  }
  for (const auto& o : law->options) {
    r.accept(o.key);
    if (r.has(o.key)) spec.params.options[o.key] = r.choice(o.key, o.choices);
  }
  r.finish();
  return spec;
}

dem::ContactModelSpec read_contact(ConfigReader& parent, const std::string& key) {
  ConfigReader r = parent.section(key, true);
  dem::ContactModelSpec c;
  c.normal = read_law(r, "normal", dem::Slot::normal, "linear");
  c.damping = read_law(r, "damping", dem::Slot::damping, "viscous");
  c.tangential = read_law(r, "tangential", dem::Slot::tangential, "coulomb");
  c.rolling = read_law(r, "rolling", dem::Slot::rolling, "none");
  r.finish();
  try {
    dem::make_contact_model(c);  // cross-parameter checks (e.g. exactly one of kn, E_c)
  } catch (const std::exception& e) {
    throw ConfigError(parent.where(key) + ": " + e.what());
  }
  return c;
}

// specimen.preparation_contact: slots or single parameters laid over the material's contact law
// (a slot that names another law replaces it whole). The merged law is what the reader checks
// and what the resolved config records, so a replica's id sees every change.
dem::ContactModelSpec read_preparation_contact(ConfigReader& x, const dem::ContactModelSpec& material) {
  const std::string key = "preparation_contact";
  const YAML::Node over = x.node()[key];
  if (!over.IsMap()) throw ConfigError(x.where(key) + ": must be a map of contact slots (normal, damping, tangential, rolling)");
  const std::pair<const char*, const dem::LawSpec*> slots[] = {
      {"normal", &material.normal}, {"damping", &material.damping}, {"tangential", &material.tangential},
      {"rolling", &material.rolling}};
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    bool known = false;
    for (const auto& [name, law] : slots) known = known || k == name;
    if (!known) throw ConfigError(x.where(key) + ": unknown slot '" + k + "' (normal, damping, tangential, rolling)");
  }
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& [name, law] : slots) {
    const YAML::Node o = over[name];
    YAML::Node n(YAML::NodeType::Map);
    if (o && o.IsMap() && o["law"] && o["law"].as<std::string>() != law->name) {
      n = YAML::Clone(o);
    } else {
      n["law"] = law->name;
      for (const auto& [k, v] : law->params.values) n[k] = v;
      for (const auto& [k, v] : law->params.options) n[k] = v;
      if (o && o.IsMap())
        for (const auto& kv : o) n[kv.first.as<std::string>()] = YAML::Clone(kv.second);
    }
    merged[name] = n;
  }
  YAML::Node holder(YAML::NodeType::Map);
  holder[key] = merged;
  ConfigReader parent(holder, x.file(), "specimen", YAML::Node(YAML::NodeType::Map));
  dem::ContactModelSpec c = read_contact(parent, key);
  x.accept(key);
  x.resolved()[key] = merged;
  return c;
}

MaterialSpec read_material(ConfigReader& r) {
  MaterialSpec m;
  m.file = r.file();
  m.name = r.text("name");
  {
    ConfigReader lab = r.section("lab");
    m.specific_gravity = lab.number("specific_gravity", closed(1.0, 10.0, ""), 2.65);
    m.lab_e_min = lab.number("e_min", closed(0.0, 5.0, ""), 0.0);
    m.lab_e_max = lab.number("e_max", closed(0.0, 5.0, ""), 0.0);
    lab.finish();
  }
  {
    ConfigReader g = r.section("grading", true);
    if (g.has("sieve")) {
      m.grading.sieve = g.pairs("sieve", positive("m"), closed(0, 100, "%"));
    } else {
      m.grading.d10 = g.number("d10", positive("m"));
      m.grading.cu = g.number("cu", closed(1.0, 100.0, ""));
      m.grading.cc = g.number("cc", closed(0.05, 10.0, ""));
    }
    g.finish();
  }
  m.particle_density = r.number("particle_density", closed(100.0, 30000.0, "kg/m3"));
  m.contact = read_contact(r, "contact");
  if (r.has("wall_contact")) {
    m.wall_contact = read_contact(r, "wall_contact");
  } else {  // frictionless walls (lubricated platens, a membrane) with the particles' springs
    m.wall_contact = m.contact;
    m.wall_contact.tangential.params.values["mu"] = 0.0;
  }
  m.local_damping = r.number("local_damping", closed(0.0, 0.999, ""), 0.0);
  if (r.has("effects")) {  // absent: none, and no entry (the id of today's replicas)
    const YAML::Node list = r.node()["effects"];
    r.accept("effects");
    if (!list.IsSequence())
      throw ConfigError(r.where("effects") + ": must be a list of {effect: <name>, <key>: <value>}");
    std::vector<std::string> names;
    for (const auto& e : dem::registered_effects()) names.push_back(e.name);
    YAML::Node resolved(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < list.size(); ++i) {
      ConfigReader item(list[i], r.file(), "effects[" + std::to_string(i + 1) + "]",
                        YAML::Node(YAML::NodeType::Map));
      MaterialSpec::Effect e;
      e.name = item.choice("effect", names);
      for (const auto& p : dem::find_effect(e.name)->params) {
        item.accept(p.key);
        e.params.values[p.key] =
            item.has(p.key) ? item.number(p.key, closed(p.min, p.max, p.unit)) : p.default_value;
      }
      item.finish();
      try {  // an effect's checks among its parameters (lubrication: h_min < h_cut)
        dem::make_effect(e.name, e.params);
      } catch (const dem::Error& x) {
        throw ConfigError(item.where("effect") + ": " + x.what());
      }
      resolved.push_back(item.resolved());
      m.effects.push_back(e);
    }
    r.resolved()["effects"] = resolved;
  }
  return m;
}

bool material_is_file(const std::string& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    return root.IsMap() && root["material"] && root["material"].IsScalar();
  } catch (const YAML::Exception&) {
    return false;  // the reader reports the syntax error with its line
  }
}

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

MaterialSpec read_material_spec(const std::string& file) {
  ConfigReader r = ConfigReader::load(file);
  MaterialSpec m = read_material(r);
  r.finish();
  return m;
}

ReplicaSpec read_replica_spec(const std::string& file, const std::vector<std::string>& overrides) {
  // `material.<key>=v` overrides go to the material file when the config names one (a study
  // varies friction, stiffness or damping of a shared material file that way).
  std::vector<std::string> own = overrides, material_overrides;
  if (material_is_file(file)) {
    own.clear();
    for (const std::string& o : overrides)
      if (o.rfind("material.", 0) == 0)
        material_overrides.push_back(o.substr(9));
      else
        own.push_back(o);
  }
  ConfigReader r = ConfigReader::load(file, own);
  ReplicaSpec s;
  s.file = file;

  if (r.has("material") && r.node()["material"].IsScalar()) {
    const std::string path = resolve_path(file, r.text("material"));
    if (!fs::exists(path)) throw ConfigError(r.where("material") + " file not found: " + path);
    ConfigReader m = ConfigReader::load(path, material_overrides);
    s.material = read_material(m);
    m.finish();
    // The resolved parameters hold the material itself, not only its file name: a replica's
    // identity (the ensemble's id) must change when the material does.
    r.resolved()["material_file"] = path;
    r.resolved()["material"] = m.resolved();
  } else {
    ConfigReader m = r.section("material", true);
    s.material = read_material(m);
    m.finish();
  }
  {
    ConfigReader x = r.section("specimen", true);
    auto& sp = s.specimen;
    sp.geometry = x.choice("geometry", {"periodic", "cylinder"});
    if (sp.geometry == "periodic") {
      sp.particles = x.integer("particles", 50, 10000000);
    } else {
      sp.diameter = x.number("diameter", positive("m"), 0.070);
      sp.height = x.number("height", positive("m"), 0.140);
    }
    sp.size_scale = x.number("size_scale", positive(""), 1.0);
    sp.relative_density = x.number("relative_density", closed(0.0, 1.0, ""));
    sp.preparation = x.choice("preparation", {"friction_descent", "friction", "fixed_friction", "radius_expansion"}, "friction_descent");
    sp.seed = x.integer("seed", 0, (1L << 62), 1);
    sp.measurement_spheres = x.integer("measurement_spheres", 1, 64, 5);
    if (x.has("preparation_contact")) sp.preparation_contact = read_preparation_contact(x, s.material.contact);
    if (x.has("density_limits")) {
      sp.density_limits = x.pairs("density_limits", closed(0.0, 10.0, ""), positive(""));
      if (sp.density_limits.size() < 2) throw ConfigError(x.where("density_limits") + ": needs at least two rows [mu_prep, e]");
      for (std::size_t k = 1; k < sp.density_limits.size(); ++k)
        if (!(sp.density_limits[k].first > sp.density_limits[k - 1].first &&
              sp.density_limits[k].second > sp.density_limits[k - 1].second))
          throw ConfigError(x.where("density_limits") + ": rows must rise in both mu_prep and void ratio");
    }
    x.finish();
  }
  {
    ConfigReader x = r.section("consolidation");
    s.consolidation.sigma3 = x.number("sigma3", closed(1e3, 10e6, "Pa"), 100e3);
    s.consolidation.servo_alpha = x.number("servo_alpha", {0.0, 1.0, true, false, ""}, 0.5);
    s.consolidation.tolerance = x.number("tolerance", {0.0, 0.2, true, false, ""}, 0.01);
    x.finish();
  }
  {
    ConfigReader x = r.section("static_shear");
    s.static_shear.q = x.number("q", closed(0.0, 10e6, "Pa"), 0.0);
    s.static_shear.drainage = x.choice("drainage", {"drained", "undrained"}, "drained");
    x.finish();
  }
  {
    ConfigReader x = r.section("loading", true);
    auto& l = s.loading;
    l.test = x.choice("test", {"cyclic", "monotonic"}, "cyclic");
    if (l.test == "cyclic") {
      l.waveform = x.choice("waveform", {"biased_sine", "two_way_sine", "csv"});
      if (l.waveform == "csv") {
        l.history = resolve_path(file, x.text("history"));
        if (!fs::exists(l.history))
          throw ConfigError(x.where("history") + " file not found: " + l.history);
        l.frequency = x.number("frequency", positive("Hz"), 1.0);
      } else {
        l.frequency = x.number("frequency", positive("Hz"));
        l.amplitude = x.number("amplitude", positive("Pa"));
      }
      l.cycles = x.integer("cycles", 1, 100000, 200);
    } else {
      l.axial_strain = x.number("axial_strain", {0.0, 0.5, true, false, ""}, 0.05);
      // The laboratory's physical axial strain rate (0.5%/min, the paper's CU tests); only parts
      // that read the physical clock see it.
      l.strain_rate = x.number("strain_rate", closed(1e-9, 10.0, "1/s"), 0.005 / 60.0);
    }
    x.finish();
  }
  if (r.has("drainage")) {  // absent: undrained, and no entry (the id of today's replicas)
    ConfigReader x = r.section("drainage");
    std::vector<std::string> names;
    for (const auto& d : drainage_laws()) names.push_back(d.name);
    s.drainage.law = x.choice("law", names, "undrained");
    for (const auto& p : find_drainage_law(s.drainage.law)->params) {
      double v = p.default_value;
      if (p.required || x.has(p.key))
        v = x.number(p.key, closed(p.min, p.max, p.unit));
      else
        x.accept(p.key);  // a valid key here, for the unknown-key suggestion
      s.drainage.params.values[p.key] = v;
    }
    x.finish();
  }
  {
    ConfigReader x = r.section("liquefaction");
    auto& c = s.criteria;
    c.primary = x.choice("primary", {"auto", "ru", "double_amplitude", "single_amplitude",
                                     "peak_strain"}, "auto");
    c.ru = x.number("ru", {0.0, 1.0, true, false, ""}, 0.95);
    c.double_amplitude = x.number("double_amplitude", {0.0, 0.5, true, false, ""}, 0.05);
    c.single_amplitude = x.number("single_amplitude", {0.0, 0.5, true, false, ""}, 0.025);
    c.peak_strain = x.number("peak_strain", {0.0, 0.5, true, false, ""}, 0.025);
    x.finish();
  }
  {
    ConfigReader x = r.section("time_scaling");
    s.time_scaling.inertial_bound = x.number("inertial_bound", {0.0, 0.1, true, false, ""}, 1e-3);
    s.time_scaling.periods_T1 = x.number("periods_T1", closed(1.0, 1000.0, ""), 20.0);
    x.finish();
  }
  {
    ConfigReader x = r.section("timestep");
    s.timestep.safety = x.number("safety", {0.0, 1.0, true, false, ""}, 0.2);
    s.timestep.dt = x.number("dt", non_negative("s"), 0.0);
    s.timestep.dt_where = x.where("dt");
    x.finish();
  }
  {
    ConfigReader x = r.section("output");
    // Cyclic: cycles between interval records; monotonic: axial strain between records.
    if (s.loading.test == "monotonic")
      s.output.interval = x.number("interval", {0.0, 0.01, true, false, "axial strain"}, 1e-4);
    else
      s.output.interval = x.number("interval", {0.0, 10.0, true, false, "cycles"}, 0.05);
    s.output.vtk_cycles = x.numbers("vtk_cycles", non_negative("cycles"), std::vector<double>{});
    s.output.vtk_dir = x.text("vtk_dir", "");
    x.finish();
  }
  s.cache_dir = r.text("cache_dir", "");
  r.finish();

  s.source_yaml = read_text(file);
  s.overrides = overrides;
  YAML::Emitter out;
  out << r.resolved();
  s.resolved_yaml = out.c_str();
  return s;
}

}  // namespace liq::io
