#include "ensemble/identity.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "dem/effect.hpp"
#include "dem/models/registry.hpp"
#include "io/drainage_laws.hpp"
#include "liq/version.hpp"
#include "stats/hash.hpp"

namespace liq::ensemble {
namespace {
std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
}  // namespace

std::string generation_inputs(const io::ReplicaSpec& spec) {
  const auto& s = spec.specimen;
  const auto& g = spec.material.grading;
  // Appended piece by piece (GCC 12 misreads "literal" + std::string chains, -Wrestrict).
  std::string t;
  auto add = [&t](const char* key, const std::string& value) {
    t += key;
    t += value;
  };
  add("geometry=", s.geometry);
  if (s.geometry == "periodic") {
    add(" particles=", std::to_string(s.particles));
  } else {
    add(" diameter=", num(s.diameter));
    add(" height=", num(s.height));
  }
  add(" size_scale=", num(s.size_scale));
  // fixed_friction's one compression is friction_descent's first, to the bit: on one cloud, a
  // packing the descent leaves at its first compression is the same packing, so the two pair.
  add(" preparation=", s.preparation == "fixed_friction" ? std::string("friction_descent") : s.preparation);
  t += " grading=";
  if (!g.sieve.empty()) {
    for (const auto& [d, p] : g.sieve) {
      add("[", num(d));
      add(",", num(p));
      t += "]";
    }
  } else {
    add("d10=", num(g.d10));
    add(",cu=", num(g.cu));
    add(",cc=", num(g.cc));
  }
  return t;
}

std::uint64_t packing_seed(long study_seed, long packing, const std::string& inputs) {
  return stats::hash64("study " + std::to_string(study_seed) + " packing " + std::to_string(packing) + " " + inputs) >> 2;
}

bool reads_physical_clock(const io::ReplicaSpec& spec) {
  const io::MaterialSpec& m = spec.material;
  const io::DrainageDeclaration* d = io::find_drainage_law(spec.drainage.law);
  if (d && d->reads_clock) return true;
  for (const auto& e : m.effects) {
    const dem::EffectEntry* entry = dem::find_effect(e.name);
    if (entry && entry->reads_clock) return true;
  }
  for (const dem::ContactModelSpec* c : {&m.contact, &m.wall_contact})
    for (auto [slot, law] : {std::pair{dem::Slot::normal, &c->normal},
                             std::pair{dem::Slot::damping, &c->damping},
                             std::pair{dem::Slot::tangential, &c->tangential},
                             std::pair{dem::Slot::rolling, &c->rolling}}) {
      const dem::LawEntry* e = dem::find_law(slot, law->name);
      if (e && e->reads_clock) return true;
    }
  return false;
}

std::string replica_id(const io::ReplicaSpec& spec) {
  YAML::Node resolved = YAML::Load(spec.resolved_yaml);
  // The loading's physical rate (a waveform's frequency, a monotonic test's strain rate) changes
  // nothing the time-scaled integration does unless a part reads the physical clock: then it
  // is part of the replica (a CSV history's frequency sets its time axis, so it always is).
  const bool clocked = reads_physical_clock(spec);
  if (!clocked && resolved["loading"]) {
    if (spec.loading.waveform != "csv" && resolved["loading"]["frequency"])
      resolved["loading"].remove("frequency");
    if (resolved["loading"]["strain_rate"]) resolved["loading"].remove("strain_rate");
  }
  resolved.remove("cache_dir");  // where results are cached does not change them
  YAML::Emitter out;
  out << resolved;
  char b[24];
  std::snprintf(b, sizeof b, "%016llx",
                static_cast<unsigned long long>(stats::hash64(std::string("liq ") + kVersion + "\n" + out.c_str())));
  return b;
}

}  // namespace liq::ensemble
