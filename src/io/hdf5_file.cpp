#include "io/hdf5_file.hpp"

#include <algorithm>
#include <mutex>

namespace liq::io {
namespace {

// HDF5 prints an error stack to stderr by default; ours are reported as exceptions instead.
void quiet() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw H5Error("HDF5: " + what);
}

H5Handle string_type(std::size_t size) {
  H5Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(t.id(), size == 0 ? 1 : size), "string size");
  check(H5Tset_cset(t.id(), H5T_CSET_UTF8), "string charset");
  return t;
}

H5Handle vector_space(std::size_t n) {
  const hsize_t dims[1] = {hsize_t(n)};
  return H5Handle(H5Screate_simple(1, dims, nullptr), H5Sclose, "dataspace");
}

H5Handle scalar_space() { return H5Handle(H5Screate(H5S_SCALAR), H5Sclose, "scalar dataspace"); }

void write_attr(hid_t obj, const std::string& where, const std::string& name, hid_t type,
                const void* data) {
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), where + ": delete " + name);
  H5Handle space = scalar_space();
  H5Handle a(H5Acreate2(obj, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
             where + ": attribute " + name);
  check(H5Awrite(a.id(), type, data), where + ": write attribute " + name);
}

std::string read_string_attr(hid_t obj, const std::string& where, const std::string& name) {
  H5Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, where + ": attribute " + name);
  H5Handle ft(H5Aget_type(a.id()), H5Tclose, where + ": type of " + name);
  if (H5Tget_class(ft.id()) != H5T_STRING) throw H5Error(where + ": attribute " + name + " is not text");
  const std::size_t n = H5Tget_size(ft.id());
  H5Handle mt = string_type(n);
  std::string s(n, '\0');
  check(H5Aread(a.id(), mt.id(), s.data()), where + ": read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

template <class T>
void write_vector(hid_t group, const std::string& where, const std::string& name,
                  const std::vector<T>& v, hid_t file_type, hid_t mem_type) {
  H5Handle space = vector_space(v.size());
  H5Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "property list");
  if (v.size() >= 16) {
    // Series compress well (smooth signals); a handful of values is not worth a chunk index.
    const hsize_t chunk[1] = {hsize_t(std::min<std::size_t>(v.size(), 16384))};
    check(H5Pset_chunk(dcpl.id(), 1, chunk), "chunk");
    check(H5Pset_shuffle(dcpl.id()), "shuffle");
    check(H5Pset_deflate(dcpl.id(), 4), "deflate");
  }
  H5Handle d(H5Dcreate2(group, name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT),
             H5Dclose, where + "/" + name);
  if (!v.empty()) check(H5Dwrite(d.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), where + "/" + name);
}

template <class T>
std::vector<T> read_vector(hid_t group, const std::string& where, const std::string& name, hid_t mem_type) {
  H5Handle d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, where + "/" + name);
  H5Handle space(H5Dget_space(d.id()), H5Sclose, where + "/" + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  std::vector<T> v(std::size_t(std::max<hssize_t>(n, 0)));
  if (!v.empty()) check(H5Dread(d.id(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), where + "/" + name);
  return v;
}

}  // namespace

H5Handle::H5Handle(hid_t id, Closer close, const std::string& what) : id_(id), close_(close) {
  if (id < 0) throw H5Error("HDF5: cannot open or create " + what);
}

H5Handle& H5Handle::operator=(H5Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && close_) close_(id_);
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

H5Handle::~H5Handle() {
  if (id_ >= 0 && close_) close_(id_);
}

H5File H5File::create(const std::string& path, std::size_t user_block) {
  quiet();
  H5Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "file creation property list");
  if (user_block > 0 && H5Pset_userblock(fcpl.id(), hsize_t(user_block)) < 0)
    throw H5Error(path + ": invalid user block of " + std::to_string(user_block) + " bytes");
  return H5File(H5Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), H5P_DEFAULT), H5Fclose, path),
                path);
}

H5File H5File::open_read(const std::string& path) {
  quiet();
  return H5File(H5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path), path);
}

H5Group H5File::root() const {
  return H5Group(H5Handle(H5Gopen2(h_.id(), "/", H5P_DEFAULT), H5Gclose, path_ + ":/"), path_ + ":");
}

void H5File::flush() const { check(H5Fflush(h_.id(), H5F_SCOPE_GLOBAL), path_ + ": flush"); }

H5Group H5Group::create_group(const std::string& name) const {
  return H5Group(H5Handle(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                          path_ + "/" + name),
                 path_ + "/" + name);
}

H5Group H5Group::open_group(const std::string& name) const {
  return H5Group(H5Handle(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose, path_ + "/" + name),
                 path_ + "/" + name);
}

bool H5Group::has(const std::string& name) const { return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0; }

std::vector<std::string> H5Group::children() const {
  std::vector<std::string> out;
  H5G_info_t info;
  check(H5Gget_info(id(), &info), path_ + ": group info");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (n < 0) throw H5Error("HDF5: " + path_ + ": link name");
    std::string s(std::size_t(n) + 1, '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, k, s.data(), s.size(), H5P_DEFAULT);
    s.resize(std::size_t(n));
    out.push_back(s);
  }
  return out;
}

void H5Group::write(const std::string& name, const std::vector<double>& values, const std::string& unit) const {
  write_vector(id(), path_, name, values, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  H5Handle t = string_type(unit.size());
  write_attr(d.id(), path_ + "/" + name, "unit", t.id(), unit.c_str());
}

void H5Group::write(const std::string& name, const std::vector<long>& values, const std::string& unit) const {
  write_vector(id(), path_, name, values, H5T_STD_I64LE, H5T_NATIVE_LONG);
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  H5Handle t = string_type(unit.size());
  write_attr(d.id(), path_ + "/" + name, "unit", t.id(), unit.c_str());
}

void H5Group::write_text(const std::string& name, const std::string& text) const {
  H5Handle t = string_type(text.size());
  H5Handle space = scalar_space();
  H5Handle d(H5Dcreate2(id(), name.c_str(), t.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, path_ + "/" + name);
  check(H5Dwrite(d.id(), t.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()), path_ + "/" + name);
}

void H5Group::write_strings(const std::string& name, const std::vector<std::string>& values) const {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k) packed.replace(k * width, values[k].size(), values[k]);
  H5Handle t = string_type(width);
  check(H5Tset_strpad(t.id(), H5T_STR_NULLPAD), "string padding");
  H5Handle space = vector_space(values.size());
  H5Handle d(H5Dcreate2(id(), name.c_str(), t.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, path_ + "/" + name);
  if (!values.empty())
    check(H5Dwrite(d.id(), t.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), path_ + "/" + name);
}

std::vector<std::string> H5Group::read_strings(const std::string& name) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  H5Handle ft(H5Dget_type(d.id()), H5Tclose, path_ + "/" + name);
  H5Handle space(H5Dget_space(d.id()), H5Sclose, path_ + "/" + name);
  const std::size_t width = H5Tget_size(ft.id());
  const auto n = std::size_t(std::max<hssize_t>(H5Sget_simple_extent_npoints(space.id()), 0));
  H5Handle mt = string_type(width);
  check(H5Tset_strpad(mt.id(), H5T_STR_NULLPAD), "string padding");
  std::string packed(width * n, '\0');
  if (n) check(H5Dread(d.id(), mt.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), path_ + "/" + name);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < n; ++k) {
    std::string v = packed.substr(k * width, width);
    if (const auto end = v.find('\0'); end != std::string::npos) v.resize(end);
    out.push_back(v);
  }
  return out;
}

void H5Group::write_matrix(const std::string& name, std::size_t rows, std::size_t cols,
                           const std::vector<double>& values, const std::string& unit) const {
  if (values.size() != rows * cols) throw H5Error(path_ + "/" + name + ": matrix size mismatch");
  const hsize_t dims[2] = {hsize_t(rows), hsize_t(cols)};
  H5Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose, "dataspace");
  H5Handle d(H5Dcreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, path_ + "/" + name);
  if (!values.empty())
    check(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path_ + "/" + name);
  H5Handle t = string_type(unit.size());
  write_attr(d.id(), path_ + "/" + name, "unit", t.id(), unit.c_str());
}

void H5Group::copy_from(const H5Group& source, const std::string& name, const std::string& new_name) const {
  check(H5Ocopy(source.id(), name.c_str(), id(), new_name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "copy " + source.path() + "/" + name + " to " + path_ + "/" + new_name);
}

std::vector<double> H5Group::read_doubles(const std::string& name) const {
  return read_vector<double>(id(), path_, name, H5T_NATIVE_DOUBLE);
}

void H5Group::write_bytes(const std::string& name, const std::vector<char>& bytes) const {
  H5Handle space = vector_space(bytes.size());
  H5Handle d(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_UCHAR, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, path_ + "/" + name);
  if (!bytes.empty())
    check(H5Dwrite(d.id(), H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), path_ + "/" + name);
}

std::vector<char> H5Group::read_bytes(const std::string& name) const {
  return read_vector<char>(id(), path_, name, H5T_NATIVE_UCHAR);
}

std::vector<long> H5Group::read_longs(const std::string& name) const {
  return read_vector<long>(id(), path_, name, H5T_NATIVE_LONG);
}

std::string H5Group::read_text(const std::string& name) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  H5Handle ft(H5Dget_type(d.id()), H5Tclose, path_ + "/" + name);
  const std::size_t n = H5Tget_size(ft.id());
  H5Handle mt = string_type(n);
  std::string s(n, '\0');
  check(H5Dread(d.id(), mt.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()), path_ + "/" + name);
  const auto end = s.find('\0');
  if (end != std::string::npos) s.resize(end);
  return s;
}

std::string H5Group::dataset_unit(const std::string& name) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  return read_string_attr(d.id(), path_ + "/" + name, "unit");
}

void H5Group::dataset_attr(const std::string& name, const std::string& key, const std::string& value) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  H5Handle t = string_type(value.size());
  write_attr(d.id(), path_ + "/" + name, key, t.id(), value.c_str());
}

std::string H5Group::dataset_attr_text(const std::string& name, const std::string& key) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  return read_string_attr(d.id(), path_ + "/" + name, key);
}

bool H5Group::dataset_has_attr(const std::string& name, const std::string& key) const {
  H5Handle d(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose, path_ + "/" + name);
  return H5Aexists(d.id(), key.c_str()) > 0;
}

void H5Group::attr(const std::string& name, double value) const {
  write_attr(id(), path_, name, H5T_NATIVE_DOUBLE, &value);
}

void H5Group::attr(const std::string& name, long value) const {
  write_attr(id(), path_, name, H5T_NATIVE_LONG, &value);
}

void H5Group::attr(const std::string& name, const std::string& value) const {
  H5Handle t = string_type(value.size());
  write_attr(id(), path_, name, t.id(), value.c_str());
}

double H5Group::attr_double(const std::string& name) const {
  H5Handle a(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose, path_ + ": attribute " + name);
  double v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), path_ + ": attribute " + name);
  return v;
}

long H5Group::attr_long(const std::string& name) const {
  H5Handle a(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose, path_ + ": attribute " + name);
  long v = 0;
  check(H5Aread(a.id(), H5T_NATIVE_LONG, &v), path_ + ": attribute " + name);
  return v;
}

std::string H5Group::attr_text(const std::string& name) const { return read_string_attr(id(), path_, name); }

bool H5Group::has_attr(const std::string& name) const { return H5Aexists(id(), name.c_str()) > 0; }

}  // namespace liq::io
