#include "md/io/checkpoint.hpp"

#include <fmt/format.h>

#include "haff/git_commit.hpp"
#include "haff/version.hpp"
#include "md/io/file_guard.hpp"

namespace haff::md::io {

namespace {
constexpr const char* format_name = "haff checkpoint";
// 2: every dataset carries a checksum (Fletcher32 filter on numbers, an FNV-1a hash attribute on
// strings), verified when read. 1: the same layout without checksums (still read).
constexpr std::int64_t format_version = 2;
constexpr const char* text_hash = "fnv1a64";

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void list_arrays(const h5::Group& group, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& child : group.children()) {
    if (group.is_group(child))
      list_arrays(group.open_group(child), prefix + child + "/", out);
    else
      out.push_back(prefix + child);
  }
}
}  // namespace

CheckpointWriter::CheckpointWriter(std::filesystem::path path)
    : output_(std::make_unique<AtomicOutput>(std::move(path), AtomicOutput::IfExists::replace)),
      file_(h5::File::create(output_->temporary())) {
  const auto root = file_.root();
  root.set_attribute("format", format_name);
  root.set_attribute("format_version", format_version);
  root.set_attribute("written_by", fmt::format("haff {} (commit {})", haff::version, haff::git_commit));
  arrays_ = root.create_group("arrays");
  scalars_ = root.create_group("values");
}

CheckpointWriter::~CheckpointWriter() = default;

void CheckpointWriter::put(std::string_view name, std::span<const double> values) {
  arrays_.write_checksummed<double>(name, values);
}
void CheckpointWriter::put(std::string_view name, std::span<const std::int64_t> values) {
  arrays_.write_checksummed<std::int64_t>(name, values);
}
void CheckpointWriter::put(std::string_view name, std::span<const std::uint64_t> values) {
  arrays_.write_checksummed<std::uint64_t>(name, values);
}

void CheckpointWriter::put(std::string_view name, const stats::EnsembleTable& table) {
  const std::string n(name);
  std::vector<std::uint64_t> shape(table.shape().begin(), table.shape().end());
  put(n + "/shape", std::span<const std::uint64_t>(shape));
  const auto r = table.realisations();
  put(n + "/realisations", std::span<const std::int64_t>(r));
  const auto v = table.values();
  put(n + "/values", std::span<const double>(v));
}

void CheckpointWriter::set(std::string_view name, double value) {
  scalars_.write_checksummed<double>(name, std::span<const double>(&value, 1));
}
void CheckpointWriter::set(std::string_view name, std::int64_t value) {
  scalars_.write_checksummed<std::int64_t>(name, std::span<const std::int64_t>(&value, 1));
}
void CheckpointWriter::set(std::string_view name, std::uint64_t value) {
  scalars_.write_checksummed<std::uint64_t>(name, std::span<const std::uint64_t>(&value, 1));
}
void CheckpointWriter::set(std::string_view name, std::string_view value) {
  scalars_.write_string(name, value).set_attribute(text_hash, fnv1a(value));
}

void CheckpointWriter::commit() {
  arrays_ = {};
  scalars_ = {};
  file_.close();
  output_->commit();
}

FileKind file_kind(const std::filesystem::path& path) {
  if (!not_a_regular_file(path).empty()) return FileKind::not_hdf5;
  const std::string p = path.string();
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // haff reports errors itself (md/io/h5.hpp)
  if (H5Fis_hdf5(p.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return FileKind::not_hdf5;
  }
  try {
    const auto file = h5::File::open(path);
    const auto root = file.root();
    if (root.has_attribute("format") && root.string_attribute("format") == format_name) return FileKind::checkpoint;
    if (root.exists("h5md")) return FileKind::result;
  } catch (const Error&) {
    return FileKind::other_hdf5;
  }
  return FileKind::other_hdf5;
}

const char* describe(FileKind kind) {
  switch (kind) {
    case FileKind::checkpoint:
      return "a haff checkpoint";
    case FileKind::result:
      return "a result file (H5MD), not a checkpoint";
    case FileKind::other_hdf5:
      return "an HDF5 file that is not a haff checkpoint";
    case FileKind::not_hdf5:
      return "not a haff checkpoint (not even an HDF5 file)";
  }
  return "?";
}

CheckpointReader::CheckpointReader(const std::filesystem::path& path) : file_(h5::File::open(path)) {
  const auto root = file_.root();
  if (!root.has_attribute("format") || root.string_attribute("format") != format_name)
    throw Error(fmt::format("{} is not a haff checkpoint", path.string()));
  version_ = root.attribute<std::int64_t>("format_version");
  const auto version = version_;
  if (version != format_version && version != 1)
    throw Error(fmt::format("{} is a checkpoint of format {}, this haff reads format {}", path.string(), version,
                            format_version));
  arrays_ = root.open_group("arrays");
  scalars_ = root.open_group("values");
}

bool CheckpointReader::has_array(std::string_view name) const {
  return arrays_.is_dataset(name);
}
bool CheckpointReader::has_value(std::string_view name) const {
  return scalars_.is_dataset(name);
}

std::vector<std::string> CheckpointReader::array_names() const {
  std::vector<std::string> out;
  list_arrays(arrays_, "", out);
  return out;
}

namespace {
template <h5::Element T>
std::vector<T> read_exact(const h5::Group& group, std::string_view name, const char* type, const char* what,
                          bool checksummed) {
  if (!group.is_dataset(name))
    throw Error(fmt::format("checkpoint {} has no {} \"{}\"", group.describe(), what, std::string(name)));
  const auto ds = group.open_dataset(name);
  if (!ds.holds<T>())
    throw Error(fmt::format("checkpoint {} \"{}\" is not stored as {}", what, std::string(name), type));
  // A dataset rewritten without its checksum cannot be trusted either.
  if (checksummed && !ds.has_checksum())
    throw Error(
        fmt::format("{} has lost its checksum (it was rewritten); the checkpoint cannot be trusted", ds.describe()));
  try {
    return ds.read<T>();
  } catch (const Error& e) {
    throw Error(fmt::format("the checkpoint is damaged: {}", e.what()));
  }
}
}  // namespace

std::vector<double> CheckpointReader::doubles(std::string_view name) const {
  return read_exact<double>(arrays_, name, "double", "array", version_ >= 2);
}
std::vector<std::int64_t> CheckpointReader::int64s(std::string_view name) const {
  return read_exact<std::int64_t>(arrays_, name, "int64", "array", version_ >= 2);
}
std::vector<std::uint64_t> CheckpointReader::uint64s(std::string_view name) const {
  return read_exact<std::uint64_t>(arrays_, name, "uint64", "array", version_ >= 2);
}

stats::EnsembleTable CheckpointReader::table(std::string_view name) const {
  const std::string n(name);
  const auto shape64 = uint64s(n + "/shape");
  std::vector<std::size_t> shape(shape64.begin(), shape64.end());
  const auto r = int64s(n + "/realisations");
  const auto v = doubles(n + "/values");
  return stats::EnsembleTable::from_rows(shape, r, v);
}

double CheckpointReader::real(std::string_view name) const {
  return read_exact<double>(scalars_, name, "double", "value", version_ >= 2).at(0);
}
std::int64_t CheckpointReader::int64(std::string_view name) const {
  return read_exact<std::int64_t>(scalars_, name, "int64", "value", version_ >= 2).at(0);
}
std::uint64_t CheckpointReader::uint64(std::string_view name) const {
  return read_exact<std::uint64_t>(scalars_, name, "uint64", "value", version_ >= 2).at(0);
}
std::string CheckpointReader::text(std::string_view name) const {
  if (!scalars_.is_dataset(name)) throw Error(fmt::format("checkpoint has no value \"{}\"", std::string(name)));
  const auto ds = scalars_.open_dataset(name);
  std::string value = ds.read_string();
  if (version_ >= 2 && (!ds.has_attribute(text_hash) || ds.attribute<std::uint64_t>(text_hash) != fnv1a(value)))
    throw Error(fmt::format("the checkpoint is damaged: {} does not match its checksum", ds.describe()));
  return value;
}

std::string CheckpointReader::written_by() const {
  return file_.root().string_attribute("written_by");
}

}  // namespace haff::md::io
