#include "lab/replica_file.hpp"

#include <cstdio>
#include <stdexcept>

#include "io/durable_file.hpp"
#include "io/sealed_file.hpp"
#include "io/hdf5_file.hpp"
#include "liq/version.hpp"

namespace liq::lab {
namespace {

void write_records(const io::H5Group& g, const std::vector<StateRecord>& rows) {
  for (const Field& f : state_fields()) {
    std::vector<double> v;
    v.reserve(rows.size());
    for (const StateRecord& r : rows) v.push_back(r.*f.member);
    g.write(f.name, v, f.unit);
  }
}

std::vector<StateRecord> read_records(const io::H5Group& g) {
  std::vector<StateRecord> rows;
  for (const Field& f : state_fields()) {
    if (!g.has(f.name)) continue;
    const auto v = g.read_doubles(f.name);
    if (rows.empty()) rows.resize(v.size());
    if (v.size() != rows.size()) throw std::runtime_error(g.path() + "/" + f.name + ": length differs");
    for (std::size_t k = 0; k < v.size(); ++k) rows[k].*f.member = v[k];
  }
  return rows;
}

}  // namespace

const std::vector<ResultField>& result_fields() {
  using R = ReplicaResult;
  static const std::vector<ResultField> f = {
      {"N_L", "cycles", &R::N_L},
      {"N_ru", "cycles (-1: not met)", &R::N_ru},
      {"N_double_amplitude", "cycles (-1: not met)", &R::N_double_amplitude},
      {"N_single_amplitude", "cycles (-1: not met)", &R::N_single_amplitude},
      {"N_peak_strain", "cycles (-1: not met)", &R::N_peak_strain},
      {"ru_peak", "1", &R::ru_peak},
      {"eps_peak", "1", &R::eps_peak},
      {"cycles_run", "cycles", &R::cycles_run},
      {"d50", "m", &R::d50},
      {"e_min_dem", "1", &R::e_min_dem},
      {"e_max_dem", "1", &R::e_max_dem},
      {"e_min_lab", "1", &R::e_min_lab},
      {"e_max_lab", "1", &R::e_max_lab},
      {"Dr_target", "1", &R::Dr_target},
      {"Dr_reached", "1", &R::Dr_reached},
      {"Dr_tolerance", "1", &R::Dr_tolerance},
      {"e_reached", "1", &R::e_reached},
      {"mu_prep", "1", &R::mu_prep},
      {"sigma3c", "Pa", &R::sigma3c},
      {"du_static", "Pa", &R::du_static},
      {"modulus", "Pa", &R::modulus},
      {"T1", "s", &R::T1},
      {"T_sim", "s", &R::T_sim},
      {"steps_per_cycle", "steps", &R::steps_per_cycle},
      {"dt", "s", &R::dt},
      {"dt_crit", "s", &R::dt_crit},
      {"inertial_bound", "1", &R::inertial_bound},
      {"inertial_max", "1", &R::inertial_max},
      {"clock_min", "1", &R::clock_min},
      {"wall_seconds", "s", &R::wall_seconds},
      {"seconds_per_cycle", "s", &R::seconds_per_cycle},
      {"q_error_max", "1 (of sigma_d)", &R::q_error_max},
      {"eps_v_max", "1", &R::eps_v_max},
      {"ledger_error", "1 (of sum |boundary work|)", &R::ledger_error},
      {"fluid_work", "J", &R::fluid_work},
      {"fluid_stored", "J", &R::fluid_stored},
      {"fluid_drained", "J", &R::fluid_drained},
      {"porosity0", "1", &R::porosity0},
      {"peak_q", "Pa", &R::peak_q},
      {"initial_modulus", "Pa", &R::initial_modulus},
  };
  return f;
}

void write_replica_file(const std::string& path, const io::ReplicaSpec& spec, const ReplicaResult& res,
                        const std::string& seal_id) {
  const std::string tmp = path + ".partial";
  {
    const io::H5File file = io::H5File::create(tmp, seal_id.empty() ? 0 : io::kSealBytes);
    const io::H5Group root = file.root();
    root.attr("liq_version", std::string(kVersion));
    root.attr("config_file", spec.file);
    root.write_text("config", spec.source_yaml);
    std::string overrides;
    for (const std::string& o : spec.overrides) overrides += (overrides.empty() ? "" : "\n") + o;
    root.attr("overrides", overrides);  // `--set` keys, applied over /config
    root.write_text("resolved", spec.resolved_yaml);

    const io::H5Group r = root.create_group("result");
    r.attr("status", res.status);
    r.attr("reason", res.reason);
    r.attr("stage", res.stage);
    r.attr("primary", res.primary);
    r.attr("liquefied", long(res.liquefied));
    r.attr("censored", long(res.censored));
    r.attr("flow_first_load", long(res.flow_first_load));
    r.attr("particles", res.particles);
    r.attr("packing_digest", res.packing_digest);
    for (const ResultField& f : result_fields()) {
      r.attr(f.name, res.*f.member);
    }
    const io::H5Group units = r.create_group("units");  // attributes cannot carry attributes
    for (const ResultField& f : result_fields()) units.attr(f.name, std::string(f.unit));

    const io::H5Group st = root.create_group("stages");
    for (std::size_t k = 0; k < res.stages.size(); ++k) {
      const StageCheck& s = res.stages[k];
      char key[32];
      std::snprintf(key, sizeof key, "%02zu_", k);  // names sort in stage order
      const io::H5Group g = st.create_group(key + s.stage);
      g.attr("stage", s.stage);
      g.attr("steps", s.steps);
      g.attr("stress_error", s.equilibrium.stress_error);
      g.attr("unbalanced_ratio", s.equilibrium.unbalanced_ratio);
      g.attr("kinetic_energy", s.equilibrium.kinetic);
    }
    const io::H5Group cost = root.create_group("cost");
    for (std::size_t k = 0; k < res.cost.size(); ++k) {
      const StageCost& c = res.cost[k];
      char key[32];
      std::snprintf(key, sizeof key, "%02zu_", k);
      std::string name = c.stage;
      for (char& ch : name) if (ch == ' ') ch = '_';
      const io::H5Group g = cost.create_group(key + name);
      g.attr("stage", c.stage);
      g.attr("steps", c.steps);
      g.attr("wall_seconds", c.wall_seconds);
      g.attr("attempts", c.attempts);
      if (!c.source.empty()) g.attr("source", c.source);
    }
    write_records(root.create_group("series"), res.series);
    write_records(root.create_group("extrema"), res.extrema);
    file.flush();
  }
  if (!seal_id.empty()) io::seal_file(tmp, seal_id);  // closed: every byte is final
  io::commit_file(tmp, path);
}

ReplicaResult read_replica_file(const std::string& path) {
  const io::H5File file = io::H5File::open_read(path);
  const io::H5Group root = file.root();
  const io::H5Group r = root.open_group("result");
  ReplicaResult res;
  res.status = r.attr_text("status");
  res.reason = r.attr_text("reason");
  res.stage = r.attr_text("stage");
  res.primary = r.attr_text("primary");
  res.liquefied = r.attr_long("liquefied") != 0;
  res.censored = r.attr_long("censored") != 0;
  if (r.has_attr("flow_first_load")) res.flow_first_load = r.attr_long("flow_first_load") != 0;
  res.particles = r.attr_long("particles");
  if (r.has_attr("packing_digest")) res.packing_digest = r.attr_text("packing_digest");
  for (const ResultField& f : result_fields())
    if (r.has_attr(f.name)) res.*f.member = r.attr_double(f.name);
  const io::H5Group st = root.open_group("stages");
  for (const std::string& name : st.children()) {
    const io::H5Group g = st.open_group(name);
    StageCheck s;
    s.stage = g.attr_text("stage");
    s.steps = g.attr_long("steps");
    s.equilibrium.stress_error = g.attr_double("stress_error");
    s.equilibrium.unbalanced_ratio = g.attr_double("unbalanced_ratio");
    s.equilibrium.kinetic = g.attr_double("kinetic_energy");
    res.stages.push_back(s);
  }
  if (root.has("cost")) {  // files before the cost breakdown have none
    const io::H5Group cost = root.open_group("cost");
    for (const std::string& name : cost.children()) {
      const io::H5Group g = cost.open_group(name);
      StageCost c{g.attr_text("stage"), g.attr_long("steps"), g.attr_double("wall_seconds"), g.attr_long("attempts"),
                  0, g.has_attr("source") ? g.attr_text("source") : ""};
      // files before `source`: a restored preparation was the one with no attempt
      if (!g.has_attr("source") && c.stage == "preparation" && c.attempts == 0) c.source = "cached";
      res.cost.push_back(c);
    }
  }
  res.series = read_records(root.open_group("series"));
  res.extrema = read_records(root.open_group("extrema"));
  return res;
}

}  // namespace liq::lab
