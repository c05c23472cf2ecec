#pragma once
// A checkpoint container: named one-dimensional arrays (double, int64, uint64) and named scalars
// and strings, written atomically (a checkpoint is replaced only by a complete one) and read back
// bit for bit. Every entry carries a checksum (HDF5's Fletcher32 filter on numbers, an FNV-1a
// hash on strings) that reading verifies: damaged bytes are an error naming the entry. It knows nothing about what it
// stores: the engine saves its arrays (positions, velocities, local times, event-relevant state), RNG counters and
// observer accumulators under names of its choosing; '/' in a name makes groups ("engine/velocity",
// "observers/vacf/sum").

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "md/io/atomic_file.hpp"
#include "md/io/h5.hpp"
#include "md/stats/ensemble_table.hpp"

namespace haff::md::io {

class CheckpointWriter {
 public:
  // Writes to a temporary file next to `path`; commit() replaces any previous checkpoint there.
  explicit CheckpointWriter(std::filesystem::path path);
  ~CheckpointWriter();

  void put(std::string_view name, std::span<const double> values);
  void put(std::string_view name, std::span<const std::int64_t> values);
  void put(std::string_view name, std::span<const std::uint64_t> values);
  void put(std::string_view name, const stats::EnsembleTable& table);  // records gathered so far
  void set(std::string_view name, double value);
  void set(std::string_view name, std::int64_t value);
  void set(std::string_view name, std::uint64_t value);
  void set(std::string_view name, std::string_view value);

  void commit();

 private:
  std::unique_ptr<AtomicOutput> output_;
  h5::File file_;
  h5::Group arrays_, scalars_;
};

// What a file is, so that haff replaces or removes only its own checkpoints: a haff checkpoint, a
// result file (H5MD), another HDF5 file, or no HDF5 file at all. The file is opened read-only, and
// only when it is a regular file (otherwise: not_hdf5).
enum class FileKind { checkpoint, result, other_hdf5, not_hdf5 };
FileKind file_kind(const std::filesystem::path& path);
// "a haff result file (H5MD)", "an HDF5 file that is not a haff checkpoint", ...
const char* describe(FileKind kind);

class CheckpointReader {
 public:
  // Throws io::Error if the file is missing or not a haff checkpoint.
  explicit CheckpointReader(const std::filesystem::path& path);

  [[nodiscard]] bool has_array(std::string_view name) const;
  [[nodiscard]] bool has_value(std::string_view name) const;
  [[nodiscard]] std::vector<std::string> array_names() const;  // every array, with its full name
  // Each throws io::Error, naming the entry, if it is missing or stored with another type.
  [[nodiscard]] std::vector<double> doubles(std::string_view name) const;
  [[nodiscard]] std::vector<std::int64_t> int64s(std::string_view name) const;
  [[nodiscard]] std::vector<std::uint64_t> uint64s(std::string_view name) const;
  [[nodiscard]] stats::EnsembleTable table(std::string_view name) const;
  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] std::int64_t int64(std::string_view name) const;
  [[nodiscard]] std::uint64_t uint64(std::string_view name) const;
  [[nodiscard]] std::string text(std::string_view name) const;
  // The haff version and git commit that wrote it.
  [[nodiscard]] std::string written_by() const;

 private:
  h5::File file_;
  h5::Group arrays_, scalars_;
  std::int64_t version_ = 0;
};

}  // namespace haff::md::io
