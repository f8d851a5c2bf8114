#include "lab/density_limits.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "lab/fingerprint.hpp"
#include "lab/specimen.hpp"

namespace liq::lab {
namespace {
namespace fs = std::filesystem;
constexpr const char* kProtocol = "density-limits v2: RSA 0.30, isotropic servo, 1% / 1e-3, cylinder core 3 d50 in";
constexpr std::uint64_t kReferenceSeed = 0x5eedULL;
const double kMu[] = {0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0};

void add_law(Fingerprint& f, const dem::LawSpec& l) {
  f.add(l.name);
  for (const auto& [k, v] : l.params.values) f.add(k).add(v);
  for (const auto& [k, v] : l.params.options) f.add(k).add(v);
}

std::string key_of(const io::MaterialSpec& m, const io::SpecimenSpec& s, double sigma3) {
  Fingerprint f;
  f.add(std::string(kProtocol));
  for (const auto* c : {&m.contact, &m.wall_contact})
    for (const auto* l : {&c->normal, &c->damping, &c->tangential, &c->rolling}) add_law(f, *l);
  f.add(m.particle_density);
  for (const auto& [d, p] : m.grading.sieve) f.add(d).add(p);
  f.add(m.grading.d10).add(m.grading.cu).add(m.grading.cc).add(s.size_scale);
  f.add(s.geometry).add(s.particles).add(s.diameter).add(s.height).add(sigma3);
  return f.hex();
}
}  // namespace

double DensityLimits::mu_for_void_ratio(double e) const {
  if (e <= table.front().second) return table.front().first;
  if (e >= table.back().second) return table.back().first;
  for (std::size_t k = 1; k < table.size(); ++k)
    if (e <= table[k].second) {
      const auto [m0, e0] = table[k - 1];
      const auto [m1, e1] = table[k];
      return m0 + (m1 - m0) * (e - e0) / (e1 - e0);
    }
  return table.back().first;
}

std::string cache_directory(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* d = std::getenv("LIQ_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/liq";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/liq";
  return "/tmp/liq-cache";
}

DensityLimits density_limits(const io::MaterialSpec& m, const io::SpecimenSpec& s, double sigma3,
                             const std::string& cache_dir, void (*log)(const std::string&)) {
  DensityLimits out;
  out.key = key_of(m, s, sigma3);
  const fs::path file = fs::path(cache_directory(cache_dir)) / ("density_limits_" + out.key + ".yaml");
  if (fs::exists(file)) {
    try {
      const YAML::Node y = YAML::LoadFile(file.string());
      for (const auto& row : y["table"]) out.table.emplace_back(row[0].as<double>(), row[1].as<double>());
      if (out.table.size() >= 2) {
        out.e_min = out.table.front().second;
        out.e_max = out.table.back().second;
        return out;
      }
    } catch (const std::exception&) {
      out.table.clear();  // unreadable: measure again
    }
  }
  // The reference specimen's particle count: periodic, as configured; cylinder, from a middle
  // void ratio (the count only sets the specimen's size).
  const long n = particle_count(m, s, 0.6);
  for (double mu : kMu) {
    const Specimen sp = prepare_by_friction(m, s, n, sigma3, mu, kReferenceSeed, ServoSettings{});
    out.table.emplace_back(mu, sp.void_ratio);
    out.measured_steps += sp.steps;
    if (log) {
      std::ostringstream line;
      line << "density limits: mu_prep " << mu << " -> e " << sp.void_ratio << " (" << sp.steps
           << " steps)";
      log(line.str());
    }
  }
  // Monotone in both (measurement noise can break it between close frictions).
  for (std::size_t k = 1; k < out.table.size(); ++k)
    out.table[k].second = std::max(out.table[k].second, out.table[k - 1].second + 1e-6);
  out.e_min = out.table.front().second;
  out.e_max = out.table.back().second;
  fs::create_directories(file.parent_path());
  const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp);
    f << "# liq DEM density limits (" << kProtocol << ")\n";
    f << "key: " << out.key << "\nmaterial: " << m.name << "\ntable:  # [mu_prep, void ratio]\n";
    f.precision(17);
    for (const auto& [mu, e] : out.table) f << "  - [" << mu << ", " << e << "]\n";
  }
  fs::rename(tmp, file);  // atomic: concurrent replicas never see half a file
  return out;
}

}  // namespace liq::lab
