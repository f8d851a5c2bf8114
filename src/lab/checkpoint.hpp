#pragma once
// Checkpoints of a replica in its cyclic stage, the long one (issue 13): every `every` cycles,
// and when a stop is requested (stop_request.hpp), the whole state at the top of a loading step
// goes to one file: the system (particles in their sorted order, contact history, both pair
// lists, walls or cell, clocks, step counters, the list's displacement accumulators, the
// ledger), the servo and its integral, the drainage law, the criteria, the waveform clock and the
// loop's own variables, the snapshots written and the result with its records so far.
// A replica resumed from it takes the same steps on the same numbers as one never stopped: its
// result line and every record are the same bits. Saving reads the state and changes nothing,
// so a run with checkpoints is the run without them.
// The file is valid for one replica (the resolved config) and one build (a hash of the
// executable): anything else starts the replica afresh, with a line that says why.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "dem/state_archive.hpp"
#include "io/replica_spec.hpp"
#include "lab/replica.hpp"

namespace liq::lab {

class Checkpoints {
 public:
  Checkpoints(const CheckpointSettings& settings, const io::ReplicaSpec& spec, Progress& progress);
  bool enabled() const { return !s_.path.empty(); }
  // The state to resume from, when the file holds this replica's checkpoint (else none; a
  // damaged file is moved aside as <path>.corrupt, with a line saying so).
  std::optional<dem::StateArchive> resume_from();
  double seconds_before() const { return seconds_before_; }  // wall time of the earlier runs
  // Whether to save now, at the top of the step at `cycle` (`stopping`: a stop was requested).
  bool due(double cycle, bool stopping) const;
  // Writes the saved state durably and moves the next one on; false (with a warning line) when
  // it could not be written: the one before stays.
  bool write(const dem::StateArchive& saved, double cycle);
  const std::string& path() const { return s_.path; }
  // After the replica's result is stored: the checkpoint is of no more use.
  void remove() const;
  double last_write_seconds() const { return last_seconds_; }
  std::size_t last_write_bytes() const { return last_bytes_; }

 private:
  CheckpointSettings s_;
  std::string key_;
  Progress& progress_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  double next_ = 0, seconds_before_ = 0, last_seconds_ = 0;
  std::size_t last_bytes_ = 0;
};

// The key a checkpoint is valid for: the resolved config and the executable's bytes.
std::string checkpoint_key(const io::ReplicaSpec& spec);
// The executable's bytes, hashed: a saved state steps bitwise only in the build that wrote it.
std::uint64_t build_hash();

// Saves or restores a result so far (every field and both record tables).
void checkpoint_result(dem::StateArchive& a, ReplicaResult& r);

}  // namespace liq::lab
