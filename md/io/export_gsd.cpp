#include "md/io/export_gsd.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "md/io/atomic_file.hpp"
#include "md/io/frame_observables.hpp"
#include "md/io/h5.hpp"
#include "md/io/system_error.hpp"

namespace haff::md::io {

namespace {

static_assert(std::endian::native == std::endian::little, "GSD files are little-endian; this writer copies memory");

// The file layer's element types.
enum class GsdType : std::uint8_t { uint8 = 1, uint32 = 3, uint64 = 4, int8 = 5, int32 = 7, float32 = 9, float64 = 10 };

constexpr std::uint64_t gsd_magic = 0x65DF65DF65DF65DFull;
constexpr std::uint32_t version(std::uint32_t major, std::uint32_t minor) {
  return (major << 16) | minor;
}
constexpr std::size_t name_segment = 64;  // the name list is allocated in 64-byte segments

struct Chunk {
  std::string name;
  std::uint64_t N = 0;
  std::uint32_t M = 1;
  GsdType type{};
  std::vector<char> bytes;
};

template <class T>
Chunk chunk(std::string name, std::uint64_t N, std::uint32_t M, GsdType type, const std::vector<T>& values) {
  Chunk c{std::move(name), N, M, type, std::vector<char>(values.size() * sizeof(T))};
  std::memcpy(c.bytes.data(), values.data(), c.bytes.size());
  return c;
}

// One frame's chunks in the HOOMD schema; `observables` are those of every frame
// (frame_observables), of which frame f's go to log/haff/<name>.
std::vector<Chunk> frame_chunks(const SnapshotFile& s, std::size_t f, const std::vector<FrameObservable>& observables) {
  const auto d = static_cast<std::size_t>(s.d);
  const auto L = s.edges_of(f);
  const float Lz = d == 3 ? static_cast<float>(L[2]) : 1.0f;  // HOOMD: Lz of a 2D box is ignored, 1 by convention
  std::vector<float> position(s.N * 3, 0.0f), velocity(s.N * 3, 0.0f);
  std::vector<std::int32_t> image(s.N * 3, 0);
  const auto x = s.position_of(f), v = s.velocity_of(f);
  for (std::size_t i = 0; i < s.N; ++i)
    for (std::size_t a = 0; a < d; ++a) {
      const double xi = x[i * d + a];
      position[i * 3 + a] = static_cast<float>(wrap(xi, L[a]) - 0.5 * L[a]);
      image[i * 3 + a] = static_cast<std::int32_t>(std::floor(xi / L[a]));
      velocity[i * 3 + a] = static_cast<float>(v[i * d + a]);
    }
  const auto N = static_cast<std::uint64_t>(s.N);
  std::vector<Chunk> out;
  out.push_back(chunk("configuration/box", 6, 1, GsdType::float32,
                      std::vector<float>{static_cast<float>(L[0]), static_cast<float>(L[1]), Lz, 0, 0, 0}));
  out.push_back(chunk("configuration/dimensions", 1, 1, GsdType::uint8, std::vector<std::uint8_t>{std::uint8_t(d)}));
  out.push_back(chunk("configuration/step", 1, 1, GsdType::uint64,
                      std::vector<std::uint64_t>{static_cast<std::uint64_t>(s.step[f])}));
  out.push_back(chunk("log/haff/time", 1, 1, GsdType::float64, std::vector<double>{s.time[f]}));
  for (const auto& o : observables) {
    std::size_t n = 1;
    for (auto k : o.value_shape) n *= k;
    const auto first = o.values.begin() + static_cast<std::ptrdiff_t>(f * n);
    out.push_back(chunk("log/haff/" + o.name, n, 1, GsdType::float64, std::vector<double>(first, first + n)));
  }
  out.push_back(chunk("particles/N", 1, 1, GsdType::uint32, std::vector<std::uint32_t>{static_cast<std::uint32_t>(N)}));
  out.push_back(
      chunk("particles/diameter", N, 1, GsdType::float32, std::vector<float>(s.N, static_cast<float>(s.sigma))));
  out.push_back(chunk("particles/image", N, 3, GsdType::int32, image));
  out.push_back(chunk("particles/mass", N, 1, GsdType::float32, std::vector<float>(s.N, static_cast<float>(s.mass))));
  out.push_back(chunk("particles/position", N, 3, GsdType::float32, position));
  out.push_back(chunk("particles/typeid", N, 1, GsdType::uint32, std::vector<std::uint32_t>(s.N, 0)));
  out.push_back(chunk("particles/types", 1, 2, GsdType::int8, std::vector<std::int8_t>{'A', 0}));
  out.push_back(chunk("particles/velocity", N, 3, GsdType::float32, velocity));
  return out;
}

#pragma pack(push, 1)
struct Header {
  std::uint64_t magic, index_location, index_allocated_entries, namelist_location, namelist_allocated_entries;
  std::uint32_t schema_version, gsd_version;
  std::array<char, 64> application, schema;
  std::array<char, 80> reserved;
};
struct IndexEntry {
  std::uint64_t frame, N;
  std::int64_t location;
  std::uint32_t M;
  std::uint16_t id;
  std::uint8_t type, flags;
};
#pragma pack(pop)
static_assert(sizeof(Header) == 256 && sizeof(IndexEntry) == 32);

template <std::size_t n>
std::array<char, n> text(const std::string& s) {
  std::array<char, n> a{};
  std::copy_n(s.begin(), std::min(s.size(), n - 1), a.begin());
  return a;
}

class Writer {
 public:
  explicit Writer(const std::filesystem::path& path) : path_(path) {
    errno = 0;
    out_.open(path, std::ios::binary);
    if (!out_)
      throw Error(fmt::format("cannot create {}: {}", path.string(), system_error_text(errno != 0 ? errno : EIO)));
  }
  void write(const void* data, std::size_t n) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
    if (!out_ && error_ == 0) error_ = errno != 0 ? errno : EIO;  // the stream keeps no reason
    offset_ += n;
  }
  void pad_to(std::size_t n) {
    const std::vector<char> zeros(n - offset_, 0);
    write(zeros.data(), zeros.size());
  }
  [[nodiscard]] std::uint64_t offset() const { return offset_; }
  void rewrite_header(const Header& h) {
    out_.seekp(0);
    out_.write(reinterpret_cast<const char*>(&h), sizeof h);
    out_.flush();
    if (!out_ && error_ == 0) error_ = errno != 0 ? errno : EIO;
    if (!out_) throw Error(fmt::format("writing {} failed: {}", path_.string(), system_error_text(error_)));
  }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;
  int error_ = 0;  // errno of the first failed write
};

void write_gsd(const SnapshotFile& s, const std::filesystem::path& path) {
  Writer w(path);
  Header h{};
  w.write(&h, sizeof h);  // rewritten at the end, once the index and name list are placed
  // Every frame has the same chunk names; ids are their places in the sorted name list, and the
  // index is sorted by frame, then id, as file layer 2.0 asks.
  std::map<std::string, std::uint16_t> ids;
  const auto observables = frame_observables(s);
  for (const auto& c : frame_chunks(s, 0, observables)) ids.emplace(c.name, 0);
  std::uint16_t next = 0;
  for (auto& [name, id] : ids) id = next++;
  std::vector<IndexEntry> index;
  for (std::size_t f = 0; f < s.frames(); ++f) {
    auto chunks = frame_chunks(s, f, observables);
    std::sort(chunks.begin(), chunks.end(), [](const Chunk& a, const Chunk& b) { return a.name < b.name; });
    for (const auto& c : chunks) {
      index.push_back(IndexEntry{f, c.N, static_cast<std::int64_t>(w.offset()), c.M, ids.at(c.name),
                                 static_cast<std::uint8_t>(c.type), 0});
      w.write(c.bytes.data(), c.bytes.size());
    }
  }
  std::string names;
  for (const auto& [name, id] : ids) names += name + '\0';
  const std::size_t segments = names.size() / name_segment + 1;  // at least one 0 byte ends the list
  h.namelist_location = w.offset();
  h.namelist_allocated_entries = segments;
  w.write(names.data(), names.size());
  w.pad_to(static_cast<std::size_t>(h.namelist_location) + segments * name_segment);
  // One spare entry with location 0 ends the index.
  index.push_back(IndexEntry{});
  h.index_location = w.offset();
  h.index_allocated_entries = index.size();
  w.write(index.data(), index.size() * sizeof(IndexEntry));
  h.magic = gsd_magic;
  h.gsd_version = version(2, 0);
  h.schema_version = version(1, 4);
  h.application = text<64>("haff export");
  h.schema = text<64>("hoomd");
  w.rewrite_header(h);
}

}  // namespace

void export_gsd(const SnapshotFile& s, const std::filesystem::path& path, bool force) {
  AtomicOutput output(path, force ? AtomicOutput::IfExists::replace : AtomicOutput::IfExists::refuse);
  write_gsd(s, output.temporary());
  output.commit();
}

}  // namespace haff::md::io
