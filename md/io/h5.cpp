#include "md/io/h5.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>
#include <utility>

#include <fmt/format.h>

#include "md/io/file_guard.hpp"
#include "md/io/system_error.hpp"

namespace haff::md::io::h5 {

namespace {

// HDF5 prints its error stack to stderr by default; haff reports errors itself. In thread-safe
// builds the setting is per thread, hence thread_local.
void quiet() {
  thread_local bool done = false;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    done = true;
  }
}

// HDF5's own explanation of the last failure: the outermost message and the innermost cause.
std::string reason() {
  std::vector<std::string> messages;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(e->desc ? e->desc : "");
        return 0;
      },
      &messages);
  H5Eclear2(H5E_DEFAULT);
  if (messages.empty()) return "HDF5 gave no reason";
  // A failed system call (a full disk, a lost file system) shows as "... errno = 28, error message
  // = 'No space left on device', ..." deep in the stack: that is the reason to give.
  for (const auto& m : messages) {
    const std::string tag = "error message = '";
    const auto at = m.find(tag);
    if (at == std::string::npos) continue;
    const auto end = m.find('\'', at + tag.size());
    const std::string cause =
        m.substr(at + tag.size(), end == std::string::npos ? std::string::npos : end - at - tag.size());
    if (!cause.empty()) {
      // A file size limit (ulimit -f) shows as "File too large": its value says what to change.
      const std::string note = cause == "File too large" ? file_size_limit_note() : std::string();
      return cause + note + " (" + messages.front() + ")";
    }
  }
  if (messages.size() == 1 || messages.front() == messages.back()) return messages.front();
  return messages.front() + " (" + messages.back() + ")";
}

hid_t check(hid_t id, const std::function<std::string()>& what) {
  if (id < 0) throw Error(fmt::format("HDF5: {}: {}", what(), reason()));
  return id;
}

void check_status(herr_t status, const std::function<std::string()>& what) {
  if (status < 0) throw Error(fmt::format("HDF5: {}: {}", what(), reason()));
}

template <Element T>
hid_t memory_type() {
  if constexpr (std::same_as<T, double>)
    return H5T_NATIVE_DOUBLE;
  else if constexpr (std::same_as<T, std::int64_t>)
    return H5T_NATIVE_INT64;
  else
    return H5T_NATIVE_UINT64;
}

// Explicit little-endian file types: the file reads the same on any machine.
template <Element T>
hid_t file_type() {
  if constexpr (std::same_as<T, double>)
    return H5T_IEEE_F64LE;
  else if constexpr (std::same_as<T, std::int64_t>)
    return H5T_STD_I64LE;
  else
    return H5T_STD_U64LE;
}

Handle string_type(std::size_t length) {
  Handle t(check(H5Tcopy(H5T_C_S1), [] { return std::string("cannot make a string type"); }), H5Tclose);
  check_status(H5Tset_size(t.get(), std::max<std::size_t>(1, length)), [] { return std::string("string size"); });
  check_status(H5Tset_strpad(t.get(), H5T_STR_NULLPAD), [] { return std::string("string padding"); });
  check_status(H5Tset_cset(t.get(), H5T_CSET_UTF8), [] { return std::string("string character set"); });
  return t;
}

// The enum h5py writes for numpy.bool_: int8 with FALSE = 0, TRUE = 1.
Handle bool_type() {
  Handle t(check(H5Tenum_create(H5T_NATIVE_INT8), [] { return std::string("cannot make the boolean type"); }),
           H5Tclose);
  std::int8_t v = 0;
  H5Tenum_insert(t.get(), "FALSE", &v);
  v = 1;
  H5Tenum_insert(t.get(), "TRUE", &v);
  return t;
}

Handle dataspace(const std::vector<hsize_t>& shape) {
  if (shape.empty()) return Handle(check(H5Screate(H5S_SCALAR), [] { return std::string("scalar space"); }), H5Sclose);
  return Handle(check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                      [] { return std::string("cannot make a dataspace"); }),
                H5Sclose);
}

std::size_t element_count(const std::vector<hsize_t>& shape) {
  std::size_t n = 1;
  for (hsize_t s : shape) n *= static_cast<std::size_t>(s);
  return n;
}

// Chunk dimensions for `dims` of elements of `element_size` bytes: at most about 1 MiB per chunk,
// whole rows (of the trailing dimensions) when a row fits, else part of one row; never more rows
// than `max_rows` (a dataset's rows, or the rows a series expects), nor a zero dimension.
std::vector<hsize_t> chunk_shape(const std::vector<hsize_t>& dims, std::size_t element_size, hsize_t max_rows) {
  const std::size_t target = (std::size_t{1} << 20) / element_size;
  std::vector<hsize_t> chunk = dims;
  std::size_t row = 1;
  for (std::size_t i = 1; i < dims.size(); ++i) row *= static_cast<std::size_t>(std::max<hsize_t>(1, dims[i]));
  chunk[0] = static_cast<hsize_t>(std::max<std::size_t>(1, target / row));
  if (max_rows > 0) chunk[0] = std::min(chunk[0], max_rows);
  if (row > target && chunk.size() > 1) {
    std::size_t rest = 1;
    for (std::size_t i = 2; i < chunk.size(); ++i) rest *= static_cast<std::size_t>(std::max<hsize_t>(1, chunk[i]));
    chunk[1] = static_cast<hsize_t>(std::max<std::size_t>(1, target / rest));
  }
  for (std::size_t i = 1; i < chunk.size(); ++i) chunk[i] = std::max<hsize_t>(1, std::min(chunk[i], dims[i]));
  return chunk;
}

// Byte shuffle then deflate: the shuffle groups the bytes of equal significance of neighbouring
// numbers, which is what lets deflate find repetition in doubles.
void set_compression(hid_t dcpl, const std::string& what) {
  check_status(H5Pset_shuffle(dcpl), [&] { return "cannot set the shuffle filter of " + what; });
  check_status(H5Pset_deflate(dcpl, deflate_level), [&] { return "cannot set the deflate filter of " + what; });
}

bool has_filter(hid_t dataset, H5Z_filter_t wanted) {
  Handle dcpl(H5Dget_create_plist(dataset), H5Pclose);
  if (!dcpl) return false;
  const int filters = H5Pget_nfilters(dcpl.get());
  for (int k = 0; k < filters; ++k) {
    unsigned flags = 0;
    std::size_t elements = 0;
    unsigned filter_config = 0;
    if (H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags, &elements, nullptr, 0, nullptr, &filter_config) ==
        wanted)
      return true;
  }
  return false;
}

std::vector<hsize_t> space_shape(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank <= 0) return {};
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

// Link creation that makes missing intermediate groups.
Handle intermediate_lcpl() {
  Handle p(check(H5Pcreate(H5P_LINK_CREATE), [] { return std::string("link property list"); }), H5Pclose);
  H5Pset_create_intermediate_group(p.get(), 1);
  return p;
}

// Reading strings from a dataset or attribute, fixed or variable length.
struct StringSource {
  hid_t type;
  hid_t space;
  std::function<herr_t(hid_t memory_type, void* buffer)> read;
};

std::vector<std::string> read_strings_from(const StringSource& src, const std::string& what) {
  const std::size_t n = static_cast<std::size_t>(std::max<hssize_t>(0, H5Sget_simple_extent_npoints(src.space)));
  if (H5Tget_class(src.type) != H5T_STRING) throw Error(fmt::format("{} does not hold strings", what));
  std::vector<std::string> out;
  if (H5Tis_variable_str(src.type) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(src.type));
    std::vector<char*> buffer(n, nullptr);
    check_status(src.read(mem.get(), buffer.data()), [&] { return "cannot read " + what; });
    for (char* s : buffer) out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(mem.get(), src.space, H5P_DEFAULT, buffer.data());
    return out;
  }
  const std::size_t width = H5Tget_size(src.type);
  Handle mem(H5Tcopy(src.type), H5Tclose);
  std::vector<char> buffer(n * width);
  check_status(src.read(mem.get(), buffer.data()), [&] { return "cannot read " + what; });
  for (std::size_t i = 0; i < n; ++i) {
    const char* s = buffer.data() + i * width;
    out.emplace_back(s, strnlen(s, width));  // null-padded or null-terminated
  }
  return out;
}

}  // namespace

// ---- Handle --------------------------------------------------------------------------------------

Handle::Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) {
  other.id_ = H5I_INVALID_HID;
}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    close_ = other.close_;
  }
  return *this;
}

void Handle::reset() noexcept {
  (void)close();
}

void Handle::release() noexcept {
  id_ = H5I_INVALID_HID;
}

herr_t Handle::close() noexcept {
  herr_t status = 0;
  if (id_ >= 0 && close_) {
    quiet();
    status = close_(id_);
    if (status < 0) H5Eclear2(H5E_DEFAULT);
  }
  id_ = H5I_INVALID_HID;
  return status;
}

// ---- Object --------------------------------------------------------------------------------------

std::string Object::name() const {
  const ssize_t n = H5Iget_name(id(), nullptr, 0);
  if (n <= 0) return "?";
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  H5Iget_name(id(), s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

std::string Object::describe() const {
  const ssize_t n = H5Fget_name(id(), nullptr, 0);
  std::string file = "?";
  if (n > 0) {
    file.assign(static_cast<std::size_t>(n) + 1, '\0');
    H5Fget_name(id(), file.data(), file.size());
    file.resize(static_cast<std::size_t>(n));
  }
  return file + ":" + name();
}

bool Object::has_attribute(std::string_view name) const {
  quiet();
  const htri_t r = H5Aexists(id(), std::string(name).c_str());
  if (r < 0) H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

std::vector<std::string> Object::attribute_names() const {
  quiet();
  std::vector<std::string> out;
  H5Aiterate2(
      id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
      },
      &out);
  return out;
}

namespace {

// Creates (replacing) an attribute of `type` and `shape` on `object` and writes `data`.
void put_attribute(const Object& object, std::string_view name, hid_t type, hid_t memory,
                   const std::vector<hsize_t>& shape, const void* data) {
  quiet();
  const std::string n(name);
  if (object.has_attribute(name))
    check_status(H5Adelete(object.id(), n.c_str()), [&] { return "cannot replace attribute " + n; });
  Handle space = dataspace(shape);
  Handle attr(check(H5Acreate2(object.id(), n.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    [&] { return fmt::format("cannot create attribute {} on {}", n, object.describe()); }),
              H5Aclose);
  if (element_count(shape) > 0)
    check_status(H5Awrite(attr.get(), memory, data),
                 [&] { return fmt::format("cannot write attribute {} on {}", n, object.describe()); });
}

Handle open_attribute(const Object& object, std::string_view name) {
  quiet();
  const std::string n(name);
  if (!object.has_attribute(name)) throw Error(fmt::format("{} has no attribute \"{}\"", object.describe(), n));
  return Handle(check(H5Aopen(object.id(), n.c_str(), H5P_DEFAULT),
                      [&] { return fmt::format("cannot open attribute {} on {}", n, object.describe()); }),
                H5Aclose);
}

std::vector<std::string> read_attribute_strings(const Object& object, std::string_view name) {
  Handle attr = open_attribute(object, name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  return read_strings_from(
      {type.get(), space.get(), [&](hid_t mem, void* buf) { return H5Aread(attr.get(), mem, buf); }},
      fmt::format("attribute {} of {}", name, object.describe()));
}

// Width of a fixed-length string type that holds every value (at least 1: HDF5 has no 0-size type).
std::size_t max_width(const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  return width;
}

}  // namespace

template <Element T>
void Object::set_attribute(std::string_view name, T value) const {
  put_attribute(*this, name, file_type<T>(), memory_type<T>(), {}, &value);
}

template <Element T>
void Object::set_attribute(std::string_view name, std::span<const T> values) const {
  put_attribute(*this, name, file_type<T>(), memory_type<T>(), {values.size()}, values.data());
}

void Object::set_attribute(std::string_view name, std::string_view value) const {
  Handle type = string_type(value.size());
  std::string buffer(std::max<std::size_t>(1, value.size()), '\0');
  std::memcpy(buffer.data(), value.data(), value.size());
  put_attribute(*this, name, type.get(), type.get(), {}, buffer.data());
}

void Object::set_attribute(std::string_view name, const std::vector<std::string>& values) const {
  const std::size_t width = max_width(values);
  Handle type = string_type(width);
  std::vector<char> buffer(values.size() * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::memcpy(buffer.data() + i * width, values[i].data(), values[i].size());
  put_attribute(*this, name, type.get(), type.get(), {values.size()}, buffer.data());
}

void Object::set_bool_attribute(std::string_view name, bool value) const {
  Handle type = bool_type();
  const std::int8_t v = value ? 1 : 0;
  put_attribute(*this, name, type.get(), type.get(), {}, &v);
}

void Object::set_bool_attribute(std::string_view name, const std::vector<bool>& values) const {
  Handle type = bool_type();
  std::vector<std::int8_t> v(values.begin(), values.end());
  put_attribute(*this, name, type.get(), type.get(), {values.size()}, v.data());
}

template <Element T>
std::vector<T> Object::attribute_array(std::string_view name) const {
  Handle attr = open_attribute(*this, name);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const auto n = static_cast<std::size_t>(std::max<hssize_t>(0, H5Sget_simple_extent_npoints(space.get())));
  std::vector<T> out(n);
  if (n > 0)
    check_status(H5Aread(attr.get(), memory_type<T>(), out.data()),
                 [&] { return fmt::format("cannot read attribute {} of {}", name, describe()); });
  return out;
}

template <Element T>
T Object::attribute(std::string_view name) const {
  const auto v = attribute_array<T>(name);
  if (v.size() != 1)
    throw Error(fmt::format("attribute {} of {} has {} values, expected one", name, describe(), v.size()));
  return v[0];
}

std::string Object::string_attribute(std::string_view name) const {
  const auto v = read_attribute_strings(*this, name);
  if (v.size() != 1)
    throw Error(fmt::format("attribute {} of {} has {} strings, expected one", name, describe(), v.size()));
  return v[0];
}

std::vector<std::string> Object::string_array_attribute(std::string_view name) const {
  return read_attribute_strings(*this, name);
}

bool Object::bool_attribute(std::string_view name) const {
  Handle attr = open_attribute(*this, name);
  std::int8_t v = 0;
  Handle type = bool_type();
  check_status(H5Aread(attr.get(), type.get(), &v),
               [&] { return fmt::format("cannot read boolean attribute {} of {}", name, describe()); });
  return v != 0;
}

// ---- Dataset -------------------------------------------------------------------------------------

std::vector<hsize_t> Dataset::shape() const {
  Handle space(check(H5Dget_space(id()), [&] { return "cannot get the shape of " + describe(); }), H5Sclose);
  return space_shape(space.get());
}

std::size_t Dataset::size() const {
  return element_count(shape());
}

bool Dataset::is_string() const {
  Handle type(H5Dget_type(id()), H5Tclose);
  return H5Tget_class(type.get()) == H5T_STRING;
}

template <Element T>
bool Dataset::holds() const {
  Handle type(H5Dget_type(id()), H5Tclose);
  return H5Tequal(type.get(), file_type<T>()) > 0 || H5Tequal(type.get(), memory_type<T>()) > 0;
}

bool Dataset::has_checksum() const {
  quiet();
  return has_filter(id(), H5Z_FILTER_FLETCHER32);
}

bool Dataset::is_compressed() const {
  quiet();
  return has_filter(id(), H5Z_FILTER_DEFLATE);
}

template <Element T>
std::vector<T> Dataset::read() const {
  quiet();
  std::vector<T> out(size());
  if (!out.empty())
    check_status(H5Dread(id(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
                 [&] { return "cannot read " + describe(); });
  return out;
}

std::vector<std::string> Dataset::read_strings() const {
  quiet();
  Handle type(H5Dget_type(id()), H5Tclose);
  Handle space(H5Dget_space(id()), H5Sclose);
  return read_strings_from(
      {type.get(), space.get(),
       [&](hid_t mem, void* buf) { return H5Dread(id(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }},
      describe());
}

std::string Dataset::read_string() const {
  const auto v = read_strings();
  if (v.size() != 1) throw Error(fmt::format("{} holds {} strings, expected one", describe(), v.size()));
  return v[0];
}

template <Element T>
void Dataset::write(std::span<const T> values) const {
  quiet();
  if (values.size() != size())
    throw Error(fmt::format("{} has {} elements; cannot write {}", describe(), size(), values.size()));
  if (!values.empty())
    check_status(H5Dwrite(id(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 [&] { return "cannot write " + describe(); });
}

template <Element T>
void Dataset::append(std::span<const T> values) const {
  quiet();
  std::vector<hsize_t> dims = shape();
  if (dims.empty()) throw Error(describe() + " is a scalar; cannot append to it");
  std::size_t row = 1;
  for (std::size_t i = 1; i < dims.size(); ++i) row *= static_cast<std::size_t>(dims[i]);
  if (row == 0 || values.size() % row != 0)
    throw Error(
        fmt::format("cannot append {} values to {}, whose rows have {} values", values.size(), describe(), row));
  const hsize_t added = values.size() / row;
  if (added == 0) return;
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = added;
  dims[0] += added;
  check_status(H5Dset_extent(id(), dims.data()), [&] { return "cannot extend " + describe(); });
  Handle file_space(H5Dget_space(id()), H5Sclose);
  check_status(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
               [&] { return "cannot select rows of " + describe(); });
  Handle memory_space = dataspace(count);
  check_status(H5Dwrite(id(), memory_type<T>(), memory_space.get(), file_space.get(), H5P_DEFAULT, values.data()),
               [&] { return "cannot append to " + describe(); });
}

// ---- Group ---------------------------------------------------------------------------------------

Group Group::create_group(std::string_view path) const {
  quiet();
  const std::string p(path);
  Handle lcpl = intermediate_lcpl();
  return Group(Handle(check(H5Gcreate2(id(), p.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                            [&] { return fmt::format("cannot create group {} in {}", p, describe()); }),
                      H5Gclose));
}

Group Group::open_group(std::string_view path) const {
  quiet();
  const std::string p(path);
  if (!is_group(path)) throw Error(fmt::format("{} has no group \"{}\"", describe(), p));
  return Group(Handle(check(H5Gopen2(id(), p.c_str(), H5P_DEFAULT),
                            [&] { return fmt::format("cannot open group {} in {}", p, describe()); }),
                      H5Gclose));
}

Group Group::require_group(std::string_view path) const {
  return exists(path) ? open_group(path) : create_group(path);
}

bool Group::exists(std::string_view path) const {
  quiet();
  const std::string p(path);
  // H5Lexists fails on a missing intermediate group, so test each prefix in turn.
  for (std::size_t end = p.find('/');; end = p.find('/', end + 1)) {
    const std::string prefix = p.substr(0, end);
    if (!prefix.empty()) {
      const htri_t r = H5Lexists(id(), prefix.c_str(), H5P_DEFAULT);
      if (r <= 0) {
        if (r < 0) H5Eclear2(H5E_DEFAULT);
        return false;
      }
    }
    if (end == std::string::npos) return true;
  }
}

namespace {
H5I_type_t object_type(hid_t location, const std::string& path) {
  const hid_t o = H5Oopen(location, path.c_str(), H5P_DEFAULT);
  if (o < 0) {
    H5Eclear2(H5E_DEFAULT);
    return H5I_BADID;
  }
  const H5I_type_t t = H5Iget_type(o);
  H5Oclose(o);
  return t;
}
}  // namespace

bool Group::is_group(std::string_view path) const {
  return exists(path) && object_type(id(), std::string(path)) == H5I_GROUP;
}

bool Group::is_dataset(std::string_view path) const {
  return exists(path) && object_type(id(), std::string(path)) == H5I_DATASET;
}

std::vector<std::string> Group::children() const {
  quiet();
  std::vector<std::string> out;
  check_status(H5Literate(
                   id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
                   [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
                     static_cast<std::vector<std::string>*>(data)->emplace_back(name);
                     return 0;
                   },
                   &out),
               [&] { return "cannot list " + describe(); });
  return out;
}

template <Element T>
Dataset Group::write(std::string_view path, std::span<const T> values, const std::vector<hsize_t>& shape) const {
  quiet();
  const std::string p(path);
  if (values.size() != element_count(shape))
    throw Error(fmt::format("dataset {} in {}: {} values do not fill shape of {} elements", p, describe(),
                            values.size(), element_count(shape)));
  Handle space = dataspace(shape);
  Handle lcpl = intermediate_lcpl();
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!shape.empty() && values.size() * sizeof(T) > compress_above_bytes) {
    const auto chunk = chunk_shape(shape, sizeof(T), shape[0]);
    check_status(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()),
                 [&] { return "cannot set the chunking of " + p; });
    set_compression(dcpl.get(), p);
  }
  Dataset ds(Handle(check(H5Dcreate2(id(), p.c_str(), file_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
                          [&] { return fmt::format("cannot create dataset {} in {}", p, describe()); }),
                    H5Dclose));
  ds.write<T>(values);
  return ds;
}

template <Element T>
Dataset Group::write_checksummed(std::string_view path, std::span<const T> values) const {
  quiet();
  const std::string p(path);
  const hsize_t n = values.size(), unlimited = H5S_UNLIMITED;
  // Chunks of at most 1 MiB; the dimension is extendible only so that an empty array can be chunked.
  const hsize_t chunk = std::clamp<hsize_t>(n, 1, (1u << 20) / sizeof(T));
  Handle space(check(H5Screate_simple(1, &n, &unlimited), [] { return std::string("cannot make a dataspace"); }),
               H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  check_status(H5Pset_chunk(dcpl.get(), 1, &chunk), [&] { return "cannot set the chunking of " + p; });
  check_status(H5Pset_fletcher32(dcpl.get()), [&] { return "cannot set the checksum filter of " + p; });
  Handle lcpl = intermediate_lcpl();
  Dataset ds(Handle(check(H5Dcreate2(id(), p.c_str(), file_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
                          [&] { return fmt::format("cannot create dataset {} in {}", p, describe()); }),
                    H5Dclose));
  ds.write<T>(values);
  return ds;
}

Dataset Group::write_string(std::string_view path, std::string_view text) const {
  quiet();
  const std::string p(path);
  Handle type = string_type(text.size());
  Handle space = dataspace({});
  Handle lcpl = intermediate_lcpl();
  Dataset ds(Handle(check(H5Dcreate2(id(), p.c_str(), type.get(), space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                          [&] { return fmt::format("cannot create dataset {} in {}", p, describe()); }),
                    H5Dclose));
  std::string buffer(std::max<std::size_t>(1, text.size()), '\0');
  std::memcpy(buffer.data(), text.data(), text.size());
  check_status(H5Dwrite(ds.id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
               [&] { return "cannot write " + ds.describe(); });
  return ds;
}

Dataset Group::write_strings(std::string_view path, const std::vector<std::string>& texts) const {
  quiet();
  const std::string p(path);
  const std::size_t width = max_width(texts);
  Handle type = string_type(width);
  Handle space = dataspace({texts.size()});
  Handle lcpl = intermediate_lcpl();
  Dataset ds(Handle(check(H5Dcreate2(id(), p.c_str(), type.get(), space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                          [&] { return fmt::format("cannot create dataset {} in {}", p, describe()); }),
                    H5Dclose));
  std::vector<char> buffer(texts.size() * width, '\0');
  for (std::size_t i = 0; i < texts.size(); ++i)
    std::memcpy(buffer.data() + i * width, texts[i].data(), texts[i].size());
  if (!texts.empty())
    check_status(H5Dwrite(ds.id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
                 [&] { return "cannot write " + ds.describe(); });
  return ds;
}

template <Element T>
Dataset Group::create_series(std::string_view path, const std::vector<hsize_t>& row_shape, hsize_t expected_rows,
                             bool compress) const {
  quiet();
  const std::string p(path);
  std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED};
  dims.insert(dims.end(), row_shape.begin(), row_shape.end());
  max_dims.insert(max_dims.end(), row_shape.begin(), row_shape.end());
  // Without a known length, up to 4096 rows per chunk (a series of scalars grows in 32 kB steps).
  const auto chunk = chunk_shape(dims, sizeof(T), expected_rows > 0 ? expected_rows : 4096);
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()),
                     [] { return std::string("cannot make an extendible dataspace"); }),
               H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  check_status(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()),
               [&] { return "cannot set the chunking of " + p; });
  if (compress) set_compression(dcpl.get(), p);
  Handle lcpl = intermediate_lcpl();
  return Dataset(
      Handle(check(H5Dcreate2(id(), p.c_str(), file_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
                   [&] { return fmt::format("cannot create dataset {} in {}", p, describe()); }),
             H5Dclose));
}

Dataset Group::open_dataset(std::string_view path) const {
  quiet();
  const std::string p(path);
  if (!is_dataset(path)) throw Error(fmt::format("{} has no dataset \"{}\"", describe(), p));
  return Dataset(Handle(check(H5Dopen2(id(), p.c_str(), H5P_DEFAULT),
                              [&] { return fmt::format("cannot open dataset {} in {}", p, describe()); }),
                        H5Dclose));
}

void Group::hard_link(std::string_view target, std::string_view link_path) const {
  quiet();
  const std::string t(target), l(link_path);
  Handle lcpl = intermediate_lcpl();
  check_status(H5Lcreate_hard(id(), t.c_str(), id(), l.c_str(), lcpl.get(), H5P_DEFAULT),
               [&] { return fmt::format("cannot link {} to {} in {}", l, t, describe()); });
}

namespace {

// Bytes of raw data stored under the object `path` of `location` (every dataset below it).
double storage_below(hid_t location, const std::string& path) {
  double bytes = 0.0;
  const auto visit = [](hid_t object, const char* name, const H5O_info_t* info, void* total) -> herr_t {
    if (info->type != H5O_TYPE_DATASET) return 0;
    const hid_t ds = H5Dopen2(object, name, H5P_DEFAULT);
    if (ds >= 0) {
      *static_cast<double*>(total) += static_cast<double>(H5Dget_storage_size(ds));
      H5Dclose(ds);
    }
    return 0;
  };
  Handle object(H5Oopen(location, path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!object) return 0.0;
  H5Ovisit(object.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit, &bytes);
  H5Eclear2(H5E_DEFAULT);
  return bytes;
}

// HDF5 1.10 crashes (in H5T_close_real) when a write fails inside H5Ocopy, e.g. on a full disk or
// past a file size limit; so the room a copy of `bytes` needs is checked before it starts, with a
// margin for the metadata it adds.
void require_room_for_copy(hid_t destination, double bytes, const std::string& what) {
  const double needed = bytes * 1.1 + 65536.0;
  hsize_t size = 0;
  if (const Handle file(H5Iget_file_id(destination), H5Fclose); file) H5Fget_filesize(file.get(), &size);
  const ssize_t n = H5Fget_name(destination, nullptr, 0);
  std::string name(static_cast<std::size_t>(std::max<ssize_t>(n, 0)), '\0');
  if (n > 0) H5Fget_name(destination, name.data(), static_cast<std::size_t>(n) + 1);
  H5Eclear2(H5E_DEFAULT);
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      static_cast<double>(size) + needed > static_cast<double>(limit.rlim_cur))
    throw Error(fmt::format("HDF5: cannot copy {}: it needs about {:.0f} bytes more in {}: {}", what, needed, name,
                            system_error_text(EFBIG)));
  struct statvfs fs {};
  const std::filesystem::path directory = std::filesystem::path(name).parent_path();
  if (!name.empty() && ::statvfs(directory.empty() ? "." : directory.c_str(), &fs) == 0 &&
      static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < needed)
    throw Error(fmt::format("HDF5: cannot copy {}: it needs about {:.0f} bytes in {}: {}", what, needed, name,
                            system_error_text(ENOSPC)));
}

}  // namespace

void Group::copy(std::string_view source_path, const Group& destination, std::string_view destination_path) const {
  quiet();
  const std::string s(source_path), d(destination_path);
  require_room_for_copy(destination.id(), storage_below(id(), s), s + " of " + describe());
  Handle lcpl = intermediate_lcpl();
  check_status(H5Ocopy(id(), s.c_str(), destination.id(), d.c_str(), H5P_DEFAULT, lcpl.get()),
               [&] { return fmt::format("cannot copy {} from {} to {}", s, describe(), destination.describe()); });
}

// ---- File ----------------------------------------------------------------------------------------

void skip_library_cleanup_at_exit() {
  H5dont_atexit();
}

namespace {
// File access: the 1.8 object format, and a strong close so that close() really closes the file
// (every object in it) before it is renamed into place.
Handle file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  return fapl;
}
}  // namespace

File File::create(const std::filesystem::path& path) {
  quiet();
  Handle fapl = file_access();
  const std::string p = path.string();
  return File(
      Handle(check(H5Fcreate(p.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get()), [&] { return "cannot create " + p; }),
             H5Fclose),
      path);
}

File File::open(const std::filesystem::path& path, bool writable) {
  quiet();
  const std::string p = path.string();
  if (!std::filesystem::exists(path)) throw Error(fmt::format("cannot open {}: no such file", p));
  // HDF5 would wait forever on a FIFO with no writer, and cannot read a device or a directory.
  require_regular_input(path);
  Handle fapl = file_access();
  return File(Handle(check(H5Fopen(p.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()),
                           [&] { return fmt::format("cannot open {} (is it an HDF5 file?)", p); }),
                     H5Fclose),
              path);
}

Group File::root() const {
  quiet();
  return Group(
      Handle(check(H5Gopen2(handle_.get(), "/", H5P_DEFAULT), [&] { return "cannot open / in " + path_.string(); }),
             H5Gclose));
}

void File::flush() const {
  check_status(H5Fflush(handle_.get(), H5F_SCOPE_GLOBAL), [&] { return "cannot flush " + path_.string(); });
}

void File::close() {
  if (!handle_) return;
  quiet();
  // HDF5's reason is read before the handle's close clears the error stack.
  const herr_t status = H5Fclose(handle_.get());
  const std::string why = status < 0 ? reason() : std::string();
  handle_.release();
  if (status < 0) throw Error(fmt::format("HDF5: cannot close {}: {}", path_.string(), why));
}

// ---- explicit instantiations ---------------------------------------------------------------------

#define HAFF_H5_INSTANTIATE(T)                                                                                  \
  template void Object::set_attribute<T>(std::string_view, T) const;                                            \
  template void Object::set_attribute<T>(std::string_view, std::span<const T>) const;                           \
  template T Object::attribute<T>(std::string_view) const;                                                      \
  template std::vector<T> Object::attribute_array<T>(std::string_view) const;                                   \
  template bool Dataset::holds<T>() const;                                                                      \
  template std::vector<T> Dataset::read<T>() const;                                                             \
  template void Dataset::write<T>(std::span<const T>) const;                                                    \
  template void Dataset::append<T>(std::span<const T>) const;                                                   \
  template Dataset Group::write<T>(std::string_view, std::span<const T>, const std::vector<hsize_t>&) const;    \
  template Dataset Group::create_series<T>(std::string_view, const std::vector<hsize_t>&, hsize_t, bool) const; \
  template Dataset Group::write_checksummed<T>(std::string_view, std::span<const T>) const;

HAFF_H5_INSTANTIATE(double)
HAFF_H5_INSTANTIATE(std::int64_t)
HAFF_H5_INSTANTIATE(std::uint64_t)
#undef HAFF_H5_INSTANTIATE

}  // namespace haff::md::io::h5
