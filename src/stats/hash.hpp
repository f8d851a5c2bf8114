#pragma once
// A 64-bit content hash (FNV-1a, then SplitMix64's finaliser so nearby inputs spread over all
// bits): seeds, replica ids and packing digests. Not cryptographic; stable across builds.
#include <cstddef>
#include <cstdint>
#include <string>

namespace liq::stats {

inline std::uint64_t hash64(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) {
    h ^= p[k];
    h *= 1099511628211ull;
  }
  return h;
}

inline std::uint64_t finalise(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

inline std::uint64_t hash64(const std::string& text) { return finalise(hash64(text.data(), text.size())); }

}  // namespace liq::stats
