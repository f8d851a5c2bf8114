#include "lab/specimen_cache.hpp"

#include <cstdlib>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "dem/state_archive.hpp"
#include "io/checkpoint_file.hpp"
#include "lab/checkpoint.hpp"
#include "lab/fingerprint.hpp"
#include "liq/version.hpp"

namespace liq::lab {
namespace {
namespace fs = std::filesystem;

constexpr const char* kFormat = "liq specimen 1";

fs::path file_of(const io::ReplicaSpec& spec, const std::string& key) {
  return fs::path(cache_directory(spec.cache_dir)) / "specimens" / (key + ".h5");
}

// What a specimen carries besides the system's state.
void archive(dem::StateArchive& a, Specimen& s) {
  const dem::StateArchive::Scope scope(a, "specimen");
  a.value("d50", s.d50);
  a.value("void_ratio", s.void_ratio);
  a.value("mu_prep", s.mu_prep);
  a.value("steps", s.steps);
  a.value("attempts", s.attempts);
  a.value("descent_steps", s.descent_steps);
  a.value("equilibrium", s.equilibrium);
}

// LIQ_SPECIMEN_CACHE=off (or 0): every replica prepares its own specimen, as before the cache
// (the same results; for tests and benchmarks that need a replica's whole cost).
bool enabled() {
  const char* v = std::getenv("LIQ_SPECIMEN_CACHE");
  return !(v && (std::string(v) == "off" || std::string(v) == "0"));
}

}  // namespace

std::string specimen_key(const io::ReplicaSpec& spec, const DensityLimits& limits) {
  const YAML::Node resolved = YAML::Load(spec.resolved_yaml);
  Fingerprint f;
  f.add(std::string(kFormat)).add(std::string(kVersion)).add(std::uint64_t(build_hash()));
  f.add(YAML::Dump(resolved["material"])).add(YAML::Dump(resolved["specimen"]));
  f.add(spec.consolidation.sigma3);
  f.add(limits.e_min).add(limits.e_max);
  for (const auto& [mu, e] : limits.table) f.add(mu).add(e);
  return f.hex();
}

std::optional<Specimen> load_specimen(const io::ReplicaSpec& spec, const io::MaterialSpec& prepared_with,
                                      const std::string& key, Progress& progress) {
  if (!enabled()) return std::nullopt;
  const fs::path file = file_of(spec, key);
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  if (const std::string problem = io::checkpoint_problem(file.string(), key); !problem.empty()) {
    progress.info("specimen cache " + file.string() + " not used (" + problem + "): preparing afresh");
    return std::nullopt;
  }
  Specimen s;
  try {
    io::CheckpointHeader header;
    dem::StateArchive a(dem::StateArchive::Mode::restore, io::read_checkpoint(file.string(), header));
    archive(a, s);
    s.cell = empty_cell(prepared_with, spec.specimen, s.mu_prep);  // the law the state was saved under
    s.cell->system().checkpoint(a);
  } catch (const std::exception& e) {  // sealed whole but unreadable here: prepare instead
    progress.info("specimen cache " + file.string() + " not used (" + std::string(e.what()) + "): preparing afresh");
    return std::nullopt;
  }
  s.spheres = measurement_spheres(*s.cell, spec.specimen.measurement_spheres, s.d50);
  progress.info("specimen restored from " + file.string());
  return s;
}

void store_specimen(const io::ReplicaSpec& spec, const std::string& key, Specimen& specimen,
                    Progress& progress) {
  if (!enabled()) return;
  const fs::path file = file_of(spec, key);
  try {
    fs::create_directories(file.parent_path());
    dem::StateArchive a(dem::StateArchive::Mode::save);
    specimen.cell->system().checkpoint(a);
    archive(a, specimen);
    io::write_checkpoint(file.string(), {key, "preparation", 0.0, 0.0}, a.blocks());
  } catch (const std::exception& e) {
    progress.info("specimen cache " + file.string() + " not written (" + std::string(e.what()) + ")");
  }
}

}  // namespace liq::lab
