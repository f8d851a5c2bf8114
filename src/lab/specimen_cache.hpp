#pragma once
// Prepared specimens kept for the next replica that needs them (DESIGN.md section 4). A study
// loads each packing under several conditions (amplitudes, frequencies, waveforms), and every
// one of those replicas would prepare the same specimen from the same seed, bit for bit: most
// of a quick replica's steps. The first keeps it in the cache directory (specimens/<key>.h5),
// the others restore it: the state the preparation ended in (the system's checkpoint) and what
// it reports (void ratio, friction, steps, attempts, equilibrium). A restored specimen steps as
// the prepared one would, so a replica's result does not depend on whether it found one.
// The key covers every input of the preparation (the resolved material and specimen,
// sigma'_3c, the density limits it aimed by) and the build (the executable's hash); the file is
// sealed with it and written durably, so a file cut short or of another build is never read.
#include <optional>
#include <string>

#include "io/replica_spec.hpp"
#include "lab/density_limits.hpp"
#include "lab/replica.hpp"
#include "lab/specimen.hpp"

namespace liq::lab {

std::string specimen_key(const io::ReplicaSpec& spec, const DensityLimits& limits);

// The specimen of `key`, if the cache holds a whole one (a damaged file is ignored, with a line),
// in a system of the material it was prepared with, at its friction mu_prep.
std::optional<Specimen> load_specimen(const io::ReplicaSpec& spec, const io::MaterialSpec& prepared_with,
                                      const std::string& key, Progress& progress);

// Keeps the specimen as its preparation left it (between two steps, friction mu_prep; its state
// is read, not changed); a cache that cannot be written costs a line, never the replica.
void store_specimen(const io::ReplicaSpec& spec, const std::string& key, Specimen& specimen,
                    Progress& progress);

}  // namespace liq::lab
