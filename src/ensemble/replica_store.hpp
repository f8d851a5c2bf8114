#pragma once
// Durable results: one HDF5 file per finished replica, <dir>/<id>.h5, written to a temporary
// name, fsync'd, renamed into place and the directory fsync'd (io/durable_file.hpp), so a
// SIGKILL at any moment leaves every finished replica whole; a half-written one is only ever a
// `.partial` file, removed on the next start. Each file is sealed with its id, length and a
// checksum of every byte (io/sealed_file.hpp); a stored file that fails its seal or cannot be
// read (a disk fault, a copy cut short) is moved aside as `<id>.h5.corrupt` and run again.
#include <set>
#include <string>

#include "io/replica_spec.hpp"
#include "lab/replica.hpp"

namespace liq::ensemble {

class ReplicaStore {
 public:
  explicit ReplicaStore(std::string dir);
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& id) const;
  std::string checkpoint_path(const std::string& id) const;  // <id>.h5.checkpoint
  bool has(const std::string& id) const;
  std::set<std::string> finished() const;  // ids with a complete file
  long remove_partials() const;            // leftovers of an interrupted write
  // "" when the stored file of `id` is whole (its seal holds and it reads back); else why not.
  // A file from before seals is accepted when it reads back.
  std::string problem(const std::string& id) const;
  // Moves a failed file aside as <id>.h5.corrupt (replacing an older one); returns that path.
  std::string quarantine(const std::string& id) const;
  // Checks every stored file; moves aside and reports (on stderr, naming each file and why)
  // those that fail. Returns the ids kept.
  std::set<std::string> verified() const;
  void put(const std::string& id, const io::ReplicaSpec& spec, const lab::ReplicaResult& r) const;
  lab::ReplicaResult get(const std::string& id) const;

 private:
  std::string dir_;
};

// "<study>.h5" -> "<study>.replicas"
std::string store_dir_for(const std::string& study_file);

}  // namespace liq::ensemble
