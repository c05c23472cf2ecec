#pragma once
// Per-particle storage of the engine.
//
// The data a pair check reads about the other particle (position at its local time, velocity,
// local time) plus the cell-list link and the velocity-change counter are packed into one
// 64-byte record (48 in 2D): a neighbour scan follows cell links to particles scattered in
// memory, and one record per particle means one cache line per neighbour instead of one per
// coordinate array (measured in bench/micro_layout.cpp, docs/engine.md). Everything else
// (predicted events, cells, images, identities) lives in separate arrays that only the particle's
// own events touch.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include "md/common/huge_buffer.hpp"
#include "md/common/permute.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"

namespace haff::md {

inline constexpr std::uint32_t no_particle = std::numeric_limits<std::uint32_t>::max();

template <int D>
struct alignas(16) Particle {
  Vec<D> x{};               // position at local time t, folded into the box (up to round-off)
  Vec<D> v{};               // current velocity
  double t = 0.0;           // local time of x
  std::int32_t next = -1;   // next particle in the same cell, -1 at the end
  std::uint32_t count = 0;  // velocity changes so far: a prediction involving this particle is
                            // valid while the count it recorded is unchanged
};
static_assert(sizeof(Particle<3>) == 64);
static_assert(sizeof(Particle<2>) == 48);

// The one event a particle holds: the earliest collision found among the pairs it has checked
// since its velocity last changed, and the time it leaves its cell. Its calendar time is the
// earlier of the two (and of a thermostat's per-particle time, if any).
template <int D>
struct EventSlot {
  double collision = std::numeric_limits<double>::infinity();
  double crossing = std::numeric_limits<double>::infinity();
  double time = std::numeric_limits<double>::infinity();  // calendar time (while in the calendar)
  std::uint32_t partner = no_particle;
  std::uint32_t partner_count = 0;
  std::array<std::int32_t, D> cell{};
  std::int32_t cell_lin = 0;        // linear index of cell
  std::int32_t calendar_next = -1;  // calendar link and bucket (md/edmd/calendar.hpp)
  std::int32_t calendar_bucket = std::numeric_limits<std::int32_t>::min();
  std::uint32_t id = 0;           // stable identity 0..N-1 (memory order changes on reordering)
  std::int8_t crossing_face = 0;  // 2 * axis + (1 if towards +, 0 if towards -)
};

// Everything the engine touches at a particle's own event, in one 128-byte block: the hot record
// in the first cache line, the event slot, calendar links and identity in the second. Intel's
// adjacent-line prefetcher fetches the pair together, so an event costs one memory round trip
// instead of two (docs/engine.md, "Memory layout").
template <int D>
struct alignas(128) ParticleBlock {
  Particle<D> hot;
  EventSlot<D> slot;
};
static_assert(sizeof(ParticleBlock<3>) == 128);
static_assert(sizeof(ParticleBlock<2>) == 128);

// Fixed-size array of blocks in 2 MiB-aligned memory, advised to the kernel as huge-page backed
// (transparent huge pages): random access over hundreds of megabytes otherwise spends much of its
// time in page-table walks.
template <int D>
class BlockArray {
 public:
  BlockArray() = default;
  explicit BlockArray(std::size_t n) : n_(n), data_(allocate_huge<ParticleBlock<D>>(n)) {
    for (std::size_t i = 0; i < n; ++i) new (&data_.get()[i]) ParticleBlock<D>();
  }
  ParticleBlock<D>& operator[](std::size_t i) { return data_.get()[i]; }
  const ParticleBlock<D>& operator[](std::size_t i) const { return data_.get()[i]; }
  ParticleBlock<D>* data() { return data_.get(); }
  const ParticleBlock<D>* data() const { return data_.get(); }
  [[nodiscard]] std::size_t size() const { return n_; }
  // a[k] <- a[new_to_old[k]] in place.
  void permute(const std::vector<std::uint32_t>& new_to_old) { permute_in_place(data(), new_to_old); }

 private:
  std::size_t n_ = 0;
  HugeBuffer<ParticleBlock<D>> data_;
};

// Where a View (md/common/view.hpp) finds the particles in the engine's blocks, read in place.
template <int D>
ParticleArrays<D> block_arrays(const ParticleBlock<D>* b, const std::array<std::int32_t, D>* images) {
  const auto* base = reinterpret_cast<const std::byte*>(b);
  constexpr std::size_t stride = sizeof(ParticleBlock<D>);
  return {base + offsetof(ParticleBlock<D>, hot) + offsetof(Particle<D>, v),
          stride,
          base + offsetof(ParticleBlock<D>, hot) + offsetof(Particle<D>, x),
          stride,
          base + offsetof(ParticleBlock<D>, hot) + offsetof(Particle<D>, t),
          stride,
          base + offsetof(ParticleBlock<D>, slot) + offsetof(EventSlot<D>, id),
          stride,
          images};
}

}  // namespace haff::md
