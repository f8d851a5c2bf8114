#include "ensemble/replica_store.hpp"

#include <filesystem>
#include <stdexcept>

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

void ReplicaStore::put(const std::string& id, const io::ReplicaSpec& spec, const lab::ReplicaResult& r) const {
  lab::write_replica_file(path(id), spec, r);  // durable: io::commit_file
}

lab::ReplicaResult ReplicaStore::get(const std::string& id) const { return lab::read_replica_file(path(id)); }

}  // namespace liq::ensemble
