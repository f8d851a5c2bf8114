#pragma once
// The file of a replica's checkpoint (lab/checkpoint.hpp): an HDF5 file with the state's named
// blocks (dem/state_archive.hpp) as byte datasets /state/<k>, their names in /names, and the
// header as attributes of /: the replica's key (its resolved config and the code version),
// stage, cycle and wall time so far. Sealed with the key (sealed_file.hpp: length and checksum
// of every byte) and written durably (durable_file.hpp): a checkpoint cut short, damaged or of
// another replica or build is recognised, never half read.
#include <string>

#include "dem/state_archive.hpp"

namespace liq::io {

struct CheckpointHeader {
  std::string key;      // the replica and the build it is valid for
  std::string stage;    // "cyclic loading"
  double cycle = 0;     // the loading cycle it was taken at
  double wall_seconds = 0;  // the replica's wall time up to it, s
};

void write_checkpoint(const std::string& path, const CheckpointHeader& header,
                      const dem::StateArchive::Blocks& blocks);
// "" when `path` holds a whole checkpoint for `key`; else why not.
std::string checkpoint_problem(const std::string& path, const std::string& key);
dem::StateArchive::Blocks read_checkpoint(const std::string& path, CheckpointHeader& header);

}  // namespace liq::io
