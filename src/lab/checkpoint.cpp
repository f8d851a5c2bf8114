#include "lab/checkpoint.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/checkpoint_file.hpp"
#include "lab/replica_file.hpp"
#include "lab/stop_request.hpp"
#include "liq/version.hpp"
#include "stats/hash.hpp"

namespace liq::lab {

std::uint64_t build_hash() {
  static const std::uint64_t h = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return stats::finalise(stats::hash64(bytes.data(), bytes.size()));
  }();
  return h;
}

namespace {

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

}  // namespace

std::string checkpoint_key(const io::ReplicaSpec& spec) {
  char b[48];
  std::snprintf(b, sizeof b, "%016llx-%016llx",
                static_cast<unsigned long long>(stats::hash64(std::string("liq ") + kVersion + "\n" + spec.resolved_yaml)),
                static_cast<unsigned long long>(build_hash()));
  return b;
}

Checkpoints::Checkpoints(const CheckpointSettings& settings, const io::ReplicaSpec& spec, Progress& progress)
    : s_(settings), progress_(progress) {
  if (enabled()) key_ = checkpoint_key(spec);
  next_ = s_.every;
}

std::optional<dem::StateArchive> Checkpoints::resume_from() {
  if (!enabled()) return std::nullopt;
  // A write cut off by a kill leaves its temporary file (<path>.<pid>.partial): never read.
  const std::filesystem::path p(s_.path);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string name = e.path().filename().string(), stem = p.filename().string() + ".";
      if (name.rfind(stem, 0) == 0 && e.path().extension() == ".partial") std::filesystem::remove(e.path());
    }
  if (!std::filesystem::exists(s_.path)) return std::nullopt;
  if (!s_.resume) {
    progress_.info("checkpoint " + s_.path + " exists but is not resumed (no --resume): the replica starts "
                   "from the beginning and replaces it");
    return std::nullopt;
  }
  const std::string problem = io::checkpoint_problem(s_.path, key_);
  if (!problem.empty()) {
    if (problem.rfind("sealed as replica", 0) == 0) {
      progress_.info("checkpoint " + s_.path + " is of another replica or build (" + problem +
                     "): the replica starts from the beginning and replaces it");
    } else {
      std::filesystem::rename(s_.path, s_.path + ".corrupt");
      progress_.info("checkpoint " + s_.path + " is damaged (" + problem + "): moved aside as " + s_.path +
                     ".corrupt; the replica starts from the beginning");
    }
    return std::nullopt;
  }
  io::CheckpointHeader h;
  dem::StateArchive a(dem::StateArchive::Mode::restore, io::read_checkpoint(s_.path, h));
  seconds_before_ = h.wall_seconds;
  if (s_.every > 0) next_ = (std::floor(h.cycle / s_.every) + 1) * s_.every;
  progress_.info("resumed from checkpoint " + s_.path + " at cycle " + fmt("%.3f", h.cycle) + " (" + h.stage + ")");
  return a;
}

bool Checkpoints::due(double cycle, bool stopping) const {
  return enabled() && ((s_.every > 0 && cycle >= next_) || stopping);
}

bool Checkpoints::write(const dem::StateArchive& saved, double cycle) {
  const auto t0 = std::chrono::steady_clock::now();
  const double wall = seconds_before_ + std::chrono::duration<double>(t0 - t0_).count();
  if (s_.every > 0) next_ = (std::floor(cycle / s_.every) + 1) * s_.every;
  try {
    io::write_checkpoint(s_.path, {key_, "cyclic loading", cycle, wall}, saved.blocks());
  } catch (const std::exception& e) {
    // A checkpoint only saves time: the replica goes on, and the last one written stays valid.
    progress_.info("warning: the checkpoint at cycle " + fmt("%.3f", cycle) + " could not be written (" + e.what() +
                   "); " + (std::filesystem::exists(s_.path) ? "the one before stays" : "there is none yet") +
                   "; the replica goes on");
    return false;
  }
  last_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_bytes_ = std::filesystem::file_size(s_.path);
  progress_.info("checkpoint at cycle " + fmt("%.3f", cycle) + ": " + s_.path + " (" +
                 fmt("%.2f MB", 1e-6 * double(last_bytes_)) + ", " + fmt("%.3f s", last_seconds_) + ")");
  return true;
}

void Checkpoints::remove() const {
  if (enabled()) std::filesystem::remove(s_.path);
}

void checkpoint_result(dem::StateArchive& a, ReplicaResult& r) {
  const dem::StateArchive::Scope scope(a, "result");
  for (const ResultField& f : result_fields()) a.value(f.name, r.*f.member);
  a.text("status", r.status);
  a.text("reason", r.reason);
  a.text("stage", r.stage);
  a.text("primary", r.primary);
  a.text("packing_digest", r.packing_digest);
  a.value("liquefied", r.liquefied);
  a.value("censored", r.censored);
  a.value("flow_first_load", r.flow_first_load);
  a.value("particles", r.particles);
  long stages = long(r.stages.size());
  a.value("stages", stages);
  r.stages.resize(std::size_t(stages));
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    a.text("stage/" + std::to_string(k) + "/name", r.stages[k].stage);
    a.value("stage/" + std::to_string(k) + "/steps", r.stages[k].steps);
    a.value("stage/" + std::to_string(k) + "/equilibrium", r.stages[k].equilibrium);
  }
  long costs = long(r.cost.size());
  a.value("costs", costs);
  r.cost.resize(std::size_t(costs));
  for (std::size_t k = 0; k < r.cost.size(); ++k) {
    const std::string c = "cost/" + std::to_string(k) + "/";
    a.text(c + "stage", r.cost[k].stage);
    a.value(c + "steps", r.cost[k].steps);
    a.value(c + "wall_seconds", r.cost[k].wall_seconds);
    a.value(c + "attempts", r.cost[k].attempts);
    a.value(c + "first_step", r.cost[k].first_step);
    a.text(c + "source", r.cost[k].source);
  }
  a.values("series", r.series);
  a.values("extrema", r.extrema);
}

}  // namespace liq::lab
