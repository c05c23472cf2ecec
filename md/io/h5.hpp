#pragma once
// A thin RAII layer over the HDF5 1.10 C API: files, groups, datasets of double / int64 / uint64
// and strings, attributes, extendible chunked datasets for time series, hard links and copies.
// Numeric datasets of more than a few kilobytes are compressed (byte shuffle, then deflate: both
// built into every HDF5 and read by h5py without plugins); smaller ones stay contiguous, where a
// chunk index would cost more than compression saves.
// Every failing HDF5 call throws haff::md::io::Error naming the file, the object and HDF5's own
// reason; the library's automatic error printing is switched off.
//
// Strings are stored as fixed-length UTF-8 (H5MD 1.1 asks for fixed-length string attributes);
// h5py reads them as bytes (`.decode()`). Booleans are stored as the 8-bit enum h5py uses for
// numpy.bool_, so h5py reads them as booleans. Files use the HDF5 1.8 object format
// (H5F_LIBVER_V18), readable by any HDF5 >= 1.8.

#include <hdf5.h>

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace haff::md::io {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace h5 {

// Numeric datasets larger than this are written compressed (Group::write).
inline constexpr std::size_t compress_above_bytes = 4096;
// The deflate level: on a run's snapshots 4 gives files within 1 % of level 9's, in less time.
inline constexpr unsigned deflate_level = 4;

// Element types of numeric datasets and attributes.
template <class T>
concept Element = std::same_as<T, double> || std::same_as<T, std::int64_t> || std::same_as<T, std::uint64_t>;

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) noexcept : id_(id), close_(closer) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  [[nodiscard]] hid_t get() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ >= 0; }
  void reset() noexcept;    // closes, ignoring failure (destructors must not throw)
  herr_t close() noexcept;  // closes and returns HDF5's status
  void release() noexcept;  // forgets the identifier without closing it (it was closed elsewhere)

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// A group or a dataset: something that carries attributes.
class Object {
 public:
  [[nodiscard]] hid_t id() const { return handle_.get(); }
  [[nodiscard]] std::string name() const;      // path inside the file, e.g. "/observables/temperature"
  [[nodiscard]] std::string describe() const;  // "file.h5:/observables/temperature", for messages

  [[nodiscard]] bool has_attribute(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> attribute_names() const;
  // Writing an attribute that exists replaces it.
  template <Element T>
  void set_attribute(std::string_view name, T value) const;
  template <Element T>
  void set_attribute(std::string_view name, std::span<const T> values) const;
  void set_attribute(std::string_view name, std::string_view value) const;
  void set_attribute(std::string_view name, const char* value) const { set_attribute(name, std::string_view(value)); }
  void set_attribute(std::string_view name, const std::vector<std::string>& values) const;
  void set_bool_attribute(std::string_view name, bool value) const;
  void set_bool_attribute(std::string_view name, const std::vector<bool>& values) const;

  template <Element T>
  [[nodiscard]] T attribute(std::string_view name) const;  // a scalar (or one-element) attribute
  template <Element T>
  [[nodiscard]] std::vector<T> attribute_array(std::string_view name) const;
  [[nodiscard]] std::string string_attribute(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> string_array_attribute(std::string_view name) const;
  [[nodiscard]] bool bool_attribute(std::string_view name) const;

 protected:
  Object() = default;
  explicit Object(Handle handle) : handle_(std::move(handle)) {}
  Handle handle_;
};

class Dataset : public Object {
 public:
  Dataset() = default;
  explicit Dataset(Handle handle) : Object(std::move(handle)) {}

  [[nodiscard]] std::vector<hsize_t> shape() const;  // {} for a scalar
  [[nodiscard]] std::size_t size() const;            // number of elements
  [[nodiscard]] bool is_string() const;
  // The HDF5 type holds T exactly (same class, sign and width): for bit-exact round trips.
  template <Element T>
  [[nodiscard]] bool holds() const;
  // Written with HDF5's Fletcher32 checksum filter (Group::write_checksummed).
  [[nodiscard]] bool has_checksum() const;
  // Stored with the deflate filter (compressed).
  [[nodiscard]] bool is_compressed() const;

  // All elements, flattened in C order, converted to T by HDF5 if the stored type differs.
  template <Element T>
  [[nodiscard]] std::vector<T> read() const;
  [[nodiscard]] std::string read_string() const;  // a scalar string dataset
  [[nodiscard]] std::vector<std::string> read_strings() const;

  // Overwrites the whole dataset (values.size() must equal size()).
  template <Element T>
  void write(std::span<const T> values) const;
  // Appends rows to an extendible dataset (created by Group::create_series): values.size() must
  // be a multiple of the row size; the first dimension grows by that multiple.
  template <Element T>
  void append(std::span<const T> values) const;
};

class Group : public Object {
 public:
  Group() = default;
  explicit Group(Handle handle) : Object(std::move(handle)) {}

  // Paths are relative to this group and may contain '/'; missing intermediate groups are created.
  Group create_group(std::string_view path) const;  // throws if it exists
  [[nodiscard]] Group open_group(std::string_view path) const;
  Group require_group(std::string_view path) const;  // open, or create when absent
  [[nodiscard]] bool exists(std::string_view path) const;
  [[nodiscard]] bool is_group(std::string_view path) const;
  [[nodiscard]] bool is_dataset(std::string_view path) const;
  [[nodiscard]] std::vector<std::string> children() const;  // link names, in name order

  // A dataset of the given shape ({} = scalar) holding `values` in C order; compressed (shuffle
  // and deflate, in chunks of at most 1 MiB) when it holds more than compress_above_bytes.
  template <Element T>
  Dataset write(std::string_view path, std::span<const T> values, const std::vector<hsize_t>& shape) const;
  template <Element T>
  Dataset write(std::string_view path, const std::vector<T>& values) const {
    return write<T>(path, std::span<const T>(values), {values.size()});
  }
  template <Element T>
  Dataset write_scalar(std::string_view path, T value) const {
    return write<T>(path, std::span<const T>(&value, 1), {});
  }
  // A one-dimensional dataset, chunked, with HDF5's Fletcher32 checksum filter on every chunk:
  // reading a chunk whose bytes were damaged fails (the error says so) instead of returning them.
  template <Element T>
  Dataset write_checksummed(std::string_view path, std::span<const T> values) const;
  Dataset write_string(std::string_view path, std::string_view text) const;
  Dataset write_strings(std::string_view path, const std::vector<std::string>& texts) const;

  // An empty dataset of shape [0, row_shape...] that grows along its first dimension by append().
  // A chunk holds at most about a megabyte and never more rows than `expected_rows` (the rows the
  // caller will append, when it knows; 0: unknown), so that a short series does not reserve a
  // chunk many times its size. With `compress`, chunks are shuffled and deflated.
  template <Element T>
  Dataset create_series(std::string_view path, const std::vector<hsize_t>& row_shape, hsize_t expected_rows = 0,
                        bool compress = false) const;
  [[nodiscard]] Dataset open_dataset(std::string_view path) const;

  // A second name `link_path` for the existing object `target` (a hard link; both in this file).
  void hard_link(std::string_view target, std::string_view link_path) const;
  // Copies the object `source_path` (a group with everything below it, or a dataset) into
  // `destination` under `destination_path`, possibly in another file. Links within it are kept.
  void copy(std::string_view source_path, const Group& destination, std::string_view destination_path) const;
};

// Tells HDF5 not to run its own clean-up at exit. HDF5 1.10 crashes there (H5F__close_cb) when a
// file could not be closed, e.g. on a full disk; haff closes every file itself (a failure is an
// error it reports), so nothing is lost. Call it first in main(), before any other HDF5 call.
void skip_library_cleanup_at_exit();

class File {
 public:
  // A new file; throws if `path` exists (HDF5's exclusive create).
  static File create(const std::filesystem::path& path);
  static File open(const std::filesystem::path& path, bool writable = false);

  File() = default;
  [[nodiscard]] Group root() const;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] bool is_open() const { return static_cast<bool>(handle_); }
  void flush() const;
  // Closes and checks that everything was written; the destructor closes without checking.
  void close();

 private:
  File(Handle handle, std::filesystem::path path) : handle_(std::move(handle)), path_(std::move(path)) {}
  Handle handle_;
  std::filesystem::path path_;
};

}  // namespace h5
}  // namespace haff::md::io
