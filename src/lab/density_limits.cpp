#include "lab/density_limits.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "lab/fingerprint.hpp"
#include "lab/specimen.hpp"
#include "lab/stop_request.hpp"

namespace liq::lab {
namespace {
namespace fs = std::filesystem;
constexpr const char* kProtocol = "density-limits v2: RSA 0.30, isotropic servo, 1% / 1e-3, cylinder core 3 d50 in";
constexpr std::uint64_t kReferenceSeed = 0x5eedULL;
const double kMu[] = {0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0};

// The cached table, if there is a readable one.
bool load_cached(const fs::path& file, DensityLimits& out) {
  if (!fs::exists(file)) return false;
  try {
    const YAML::Node y = YAML::LoadFile(file.string());
    for (const auto& row : y["table"]) out.table.emplace_back(row[0].as<double>(), row[1].as<double>());
    if (out.table.size() >= 2) {
      out.e_min = out.table.front().second;
      out.e_max = out.table.back().second;
      return true;
    }
  } catch (const std::exception&) {
  }
  out.table.clear();  // unreadable: measure again
  return false;
}

// An exclusive flock on the cache entry's lock file, held while in scope. Where locks cannot be
// had (a file system without them) the limits are measured unlocked, as before.
class CacheLock {
 public:
  CacheLock(const std::string& path, void (*log)(const std::string&)) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) return;
    bool said = false;
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK && errno != EINTR) {
        ::close(fd_);
        fd_ = -1;
        return;
      }
      if (!said && log) log("density limits: another replica is measuring them; waiting for " + path);
      said = true;
      if (stop_requested()) {  // also a sign of life for the watchdog
        ::close(fd_);
        stop_if_requested("density limits");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  ~CacheLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_ = -1;
};

void add_law(Fingerprint& f, const dem::LawSpec& l) {
  f.add(l.name);
  for (const auto& [k, v] : l.params.values) f.add(k).add(v);
  for (const auto& [k, v] : l.params.options) f.add(k).add(v);
}

// The limits are void ratios measured under mu_prep, before the material's own sliding friction
// is set (prepare_by_friction), so that friction is not part of the key: a calibration's trial
// points and its as-shipped check, which differ in mu alone, share one measurement.
std::string key_of(const io::MaterialSpec& m, const io::SpecimenSpec& s, double sigma3) {
  Fingerprint f;
  f.add(std::string(kProtocol));
  const dem::LawSpec sliding = [&] {
    dem::LawSpec l = m.contact.tangential;
    l.params.values.erase("mu");
    return l;
  }();
  for (const auto* l : {&m.contact.normal, &m.contact.damping, &sliding, &m.contact.rolling}) add_law(f, *l);
  for (const auto* l : {&m.wall_contact.normal, &m.wall_contact.damping, &m.wall_contact.tangential,
                        &m.wall_contact.rolling})
    add_law(f, *l);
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
  if (load_cached(file, out)) return out;
  // One process measures, the others wait for its file: the replicas of a study that start
  // together on a new material would otherwise each measure the same limits (minutes each at
  // 2000 spheres). The lock goes with its holder's death; a waiter keeps polling the stop
  // request (and so shows the watchdog it is alive while the holder works).
  fs::create_directories(file.parent_path());
  const CacheLock lock(file.string() + ".lock", log);
  if (load_cached(file, out)) return out;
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
