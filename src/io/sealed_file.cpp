#include "io/sealed_file.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "stats/hash.hpp"

namespace liq::io {
namespace {

constexpr const char* kMagic = "liq sealed file v1";

std::vector<char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open to check its seal");
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::uint64_t body_hash(const std::vector<char>& bytes) {
  return stats::finalise(stats::hash64(bytes.data() + kSealBytes, bytes.size() - kSealBytes));
}

}  // namespace

void seal_file(const std::string& path, const std::string& id) {
  const std::vector<char> bytes = read_all(path);
  if (bytes.size() < kSealBytes) throw std::runtime_error(path + ": too short to seal");
  char block[kSealBytes] = {};
  const int n = std::snprintf(block, sizeof block, "%s\nid %s\nbytes %zu\nhash %016" PRIx64 "\n",
                              kMagic, id.c_str(), bytes.size(), body_hash(bytes));
  if (n <= 0 || std::size_t(n) >= sizeof block) throw std::runtime_error(path + ": id too long");
  std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
  out.write(block, sizeof block);
  if (!out.flush()) throw std::runtime_error(path + ": cannot write its seal");
}

std::string seal_problem(const std::string& path, const std::string& id) {
  std::vector<char> bytes;
  try {
    bytes = read_all(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (bytes.size() < kSealBytes || std::memcmp(bytes.data(), kMagic, std::strlen(kMagic)) != 0)
    return "unsealed";
  std::istringstream head(std::string(bytes.data(), strnlen(bytes.data(), kSealBytes)));
  std::string line, key, sealed_id, hash;
  std::size_t length = 0;
  std::getline(head, line);
  head >> key >> sealed_id >> key >> length >> key >> hash;
  if (!head) return "a damaged seal";
  if (sealed_id != id) return "sealed as replica " + sealed_id + ", not " + id;
  if (bytes.size() != length)
    return "cut short or extended: " + std::to_string(bytes.size()) + " bytes, sealed with " +
           std::to_string(length);
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016" PRIx64, body_hash(bytes));
  if (hash != expected) return "its content does not match its checksum";
  return "";
}

}  // namespace liq::io
