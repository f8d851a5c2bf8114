#include "ensemble/replica_store.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/sealed_file.hpp"
#include "lab/replica_file.hpp"

namespace liq::ensemble {
namespace fs = std::filesystem;

std::string store_dir_for(const std::string& study_file) {
  fs::path p(study_file);
  if (p.extension() == ".h5") p.replace_extension();
  return p.string() + ".replicas";
}

ReplicaStore::ReplicaStore(std::string dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }

std::string ReplicaStore::path(const std::string& id) const { return (fs::path(dir_) / (id + ".h5")).string(); }

std::string ReplicaStore::checkpoint_path(const std::string& id) const { return path(id) + ".checkpoint"; }

bool ReplicaStore::has(const std::string& id) const { return fs::exists(path(id)); }

std::set<std::string> ReplicaStore::finished() const {
  std::set<std::string> ids;
  for (const auto& e : fs::directory_iterator(dir_))
    if (e.path().extension() == ".h5") ids.insert(e.path().stem().string());
  return ids;
}

long ReplicaStore::remove_partials() const {
  long n = 0;
  for (const auto& e : fs::directory_iterator(dir_))
    if (e.path().extension() == ".partial") n += fs::remove(e.path()) ? 1 : 0;
  return n;
}

std::string ReplicaStore::problem(const std::string& id) const {
  const std::string seal = io::seal_problem(path(id), id);
  if (!seal.empty() && seal != "unsealed") return seal;
  try {
    lab::read_replica_file(path(id));
  } catch (const std::exception& e) {
    return std::string("unreadable (") + e.what() + ")";
  }
  return "";
}

std::string ReplicaStore::quarantine(const std::string& id) const {
  const std::string moved = path(id) + ".corrupt";
  fs::rename(path(id), moved);
  return moved;
}

std::set<std::string> ReplicaStore::verified() const {
  std::set<std::string> kept;
  for (const std::string& id : finished()) {
    const std::string why = problem(id);
    if (why.empty()) {
      kept.insert(id);
      continue;
    }
    const std::string moved = quarantine(id);
    std::fprintf(stderr, "liq: %s: %s; moved aside to %s, the replica runs again\n",
                 path(id).c_str(), why.c_str(), moved.c_str());
  }
  return kept;
}

void ReplicaStore::put(const std::string& id, const io::ReplicaSpec& spec, const lab::ReplicaResult& r) const {
  lab::write_replica_file(path(id), spec, r, id);  // durable (io::commit_file) and sealed
}

lab::ReplicaResult ReplicaStore::get(const std::string& id) const { return lab::read_replica_file(path(id)); }

}  // namespace liq::ensemble
