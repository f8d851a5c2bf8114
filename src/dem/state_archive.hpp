#pragma once
// The state of a running replica as named blocks of bytes, for checkpoints (lab/checkpoint.hpp).
// Each part lists the members it carries from one step to the next once, in a
// `checkpoint(StateArchive&)` that saves them or restores them by the archive's mode, so saving
// and restoring can never disagree. A block holds the raw bytes of trivially copyable values: a
// checkpoint is read back by the build that wrote it (the file records the version), so every
// double comes back bit for bit, which a bitwise restart needs. Names are scoped:
// "system/particles/s".
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace liq::dem {

class StateArchive {
 public:
  enum class Mode { save, restore };
  using Blocks = std::map<std::string, std::vector<char>>;

  explicit StateArchive(Mode mode, Blocks blocks = {}) : mode_(mode), blocks_(std::move(blocks)) {}
  bool saving() const { return mode_ == Mode::save; }
  const Blocks& blocks() const { return blocks_; }

  template <class T>
  void value(const std::string& name, T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (saving()) return put(name, &x, sizeof(T));
    const std::vector<char>& b = get(name, sizeof(T));
    std::memcpy(static_cast<void*>(&x), b.data(), sizeof(T));
  }
  // Eigen's fixed-size vectors and matrices (not trivially copyable, but plain doubles).
  template <int R, int C>
  void value(const std::string& name, Eigen::Matrix<double, R, C>& m) {
    if (saving()) return put(name, m.data(), sizeof(double) * R * C);
    std::memcpy(m.data(), get(name, sizeof(double) * R * C).data(), sizeof(double) * R * C);
  }
  template <class T>
  void values(const std::string& name, std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (saving()) return put(name, v.data(), v.size() * sizeof(T));
    const std::vector<char>& b = get(name, std::size_t(-1));
    if (b.size() % sizeof(T) != 0) throw_size(name, b.size(), sizeof(T));
    v.resize(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(static_cast<void*>(v.data()), b.data(), b.size());
  }
  void text(const std::string& name, std::string& s) {
    if (saving()) return put(name, s.data(), s.size());
    const std::vector<char>& b = get(name, std::size_t(-1));
    s.assign(b.begin(), b.end());
  }
  void texts(const std::string& name, std::vector<std::string>& v) {
    long n = long(v.size());
    value(name + "/count", n);
    v.resize(std::size_t(n));
    for (long k = 0; k < n; ++k) text(name + "/" + std::to_string(k), v[std::size_t(k)]);
  }

  // Names given while a Scope lives are prefixed with its name.
  class Scope {
   public:
    Scope(StateArchive& a, const std::string& name) : a_(a), saved_(a.prefix_) { a_.prefix_ += name + "/"; }
    ~Scope() { a_.prefix_ = saved_; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StateArchive& a_;
    std::string saved_;
  };

 private:
  void put(const std::string& name, const void* data, std::size_t n);
  // The block `name`; throws naming it when it is missing or (size given) of another size.
  const std::vector<char>& get(const std::string& name, std::size_t size) const;
  [[noreturn]] void throw_size(const std::string& name, std::size_t got, std::size_t want) const;

  Mode mode_;
  Blocks blocks_;
  std::string prefix_;
};

}  // namespace liq::dem
