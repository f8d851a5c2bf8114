#pragma once
// A stable 64-bit fingerprint (FNV-1a) of the inputs that define something (a packing, a
// density-limit table): text and numbers fed in order, numbers by their exact bits. Used for
// cache keys and, by the ensemble, for packing seeds.
#include <cstdint>
#include <cstring>
#include <string>

namespace liq::lab {

class Fingerprint {
 public:
  Fingerprint& add(const std::string& s) {
    bytes(s.data(), s.size());
    return add(std::uint64_t(s.size()));
  }
  Fingerprint& add(double x) {
    if (x == 0) x = 0;  // -0 and +0 alike
    return bytes(&x, sizeof x);
  }
  Fingerprint& add(std::uint64_t x) { return bytes(&x, sizeof x); }
  Fingerprint& add(long x) { return add(std::uint64_t(x)); }
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  Fingerprint& bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 1099511628211ull;
    return *this;
  }
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace liq::lab
