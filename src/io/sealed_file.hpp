#pragma once
// A seal over a whole file: the first kSealBytes of the file (an HDF5 user block, which HDF5
// reserves and never reads) hold the file's id, its length and a 64-bit hash of every byte
// after the block, so data, attributes and metadata alike are covered (HDF5's own Fletcher32
// covers chunked data only). A store checks the seal before it trusts a file: a file cut short,
// overwritten or copied under another name fails, with the reason.
#include <cstddef>
#include <string>

namespace liq::io {

inline constexpr std::size_t kSealBytes = 512;  // HDF5's smallest user block

// Writes the seal into the first kSealBytes of `path` (written with a user block that size).
void seal_file(const std::string& path, const std::string& id);

// "" when `path` carries a valid seal for `id`; else why not (no seal: "unsealed").
std::string seal_problem(const std::string& path, const std::string& id);

}  // namespace liq::io
