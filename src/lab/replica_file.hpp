#pragma once
// The HDF5 file of one replica (layout in README.md, "HDF5 layout"):
//   /config    the config YAML as given (overrides applied)    /resolved  every parameter
//   /result    attributes: status, reason, outcome, specimen, time scaling, fidelity
//   /stages/<stage>   attributes: steps, stress_error, unbalanced_ratio, kinetic_energy
//   /series/<field>   records at the output interval, each with a `unit` attribute
//   /extrema/<field>  records at every peak and trough, the same fields
// Written to a temporary name, fsync'd and renamed, so a reader never sees half a file.
#include <string>

#include "io/replica_spec.hpp"
#include "lab/replica.hpp"

namespace liq::lab {

// With a `seal_id` (a store's replica id) the file is sealed (io/sealed_file.hpp): its id,
// length and checksum over every byte, checked before a store reuses it.
void write_replica_file(const std::string& path, const io::ReplicaSpec& spec, const ReplicaResult& result,
                        const std::string& seal_id = "");
// Reads back the result attributes, the stage checks and both record tables.
ReplicaResult read_replica_file(const std::string& path);

// The scalar fields of a result with their units, listed once for files and reports.
struct ResultField {
  const char* name;
  const char* unit;
  double ReplicaResult::*member;
};
const std::vector<ResultField>& result_fields();

}  // namespace liq::lab
