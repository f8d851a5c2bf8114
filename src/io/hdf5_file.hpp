#pragma once
// A thin owner of HDF5 C API handles: files, groups, 1-D double datasets with a unit attribute,
// string datasets and scalar attributes. Every call is checked; a failure throws with the path.
// Only what the replica and study files need (their layout is in README.md).
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace liq::io {

class H5Error : public std::runtime_error {
 public:
  explicit H5Error(const std::string& what) : std::runtime_error(what) {}
};

// One hid_t with its closing function; moves, never copies.
class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close, const std::string& what);
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  H5Handle& operator=(H5Handle&& o) noexcept;
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle();
  hid_t id() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

class H5Group {
 public:
  H5Group(H5Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
  const std::string& path() const { return path_; }
  hid_t id() const { return h_.id(); }

  H5Group create_group(const std::string& name) const;
  H5Group open_group(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<std::string> children() const;

  // Datasets.
  void write(const std::string& name, const std::vector<double>& values, const std::string& unit) const;
  void write(const std::string& name, const std::vector<long>& values, const std::string& unit) const;
  void write_text(const std::string& name, const std::string& text) const;
  // A column of text (fixed-length strings): a table's names, ids, methods.
  void write_strings(const std::string& name, const std::vector<std::string>& values) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  // A rows x cols table of doubles, row-major, with its unit.
  void write_matrix(const std::string& name, std::size_t rows, std::size_t cols,
                    const std::vector<double>& values, const std::string& unit) const;
  // Copies `name` of `source` (a group or dataset, everything below it) to `new_name` here.
  void copy_from(const H5Group& source, const std::string& name, const std::string& new_name) const;
  // Raw bytes, stored as they are (no filter: a checkpoint's state, written often).
  void write_bytes(const std::string& name, const std::vector<char>& bytes) const;
  std::vector<char> read_bytes(const std::string& name) const;
  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<long> read_longs(const std::string& name) const;
  std::string read_text(const std::string& name) const;
  std::string dataset_unit(const std::string& name) const;
  // A text attribute of dataset `name` (e.g. nan_reason: why some of its values are NaN).
  void dataset_attr(const std::string& name, const std::string& key, const std::string& value) const;
  std::string dataset_attr_text(const std::string& name, const std::string& key) const;
  bool dataset_has_attr(const std::string& name, const std::string& key) const;

  // Attributes of this group.
  void attr(const std::string& name, double value) const;
  void attr(const std::string& name, long value) const;
  void attr(const std::string& name, const std::string& value) const;
  double attr_double(const std::string& name) const;
  long attr_long(const std::string& name) const;
  std::string attr_text(const std::string& name) const;
  bool has_attr(const std::string& name) const;

 private:
  H5Handle h_;
  std::string path_;
};

class H5File {
 public:
  // Truncates; `user_block` bytes (0, or a power of two >= 512) are reserved at the start.
  static H5File create(const std::string& path, std::size_t user_block = 0);
  static H5File open_read(const std::string& path);
  H5Group root() const;
  const std::string& path() const { return path_; }
  void flush() const;

 private:
  H5File(H5Handle h, std::string path) : h_(std::move(h)), path_(std::move(path)) {}
  H5Handle h_;
  std::string path_;
};

}  // namespace liq::io
