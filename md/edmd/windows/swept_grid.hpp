#pragma once
// The broad phase of the windowed engine: a uniform grid over the periodic box into which every
// particle's swept box (the box its sphere covers over a stretch of the window, inflated by
// sigma/2 and a round-off guard) is binned. Two particles can touch during a window only if
// their boxes share a cell.
//
// At a window start all boxes are binned at once by a counting sort into one flat array of 32-bit
// particle indices, cell by cell (no linked lists). Boxes made in mid-window (after a collision
// or a re-box event) go to per-cell overflow lists; the entries they replace stay behind, which
// is safe (a stale entry only adds a pair test) and is cleared at the next window start. A box
// that wraps around the periodic boundary is entered into the wrapped cells: the pair test picks
// the periodic image itself (md/edmd/windows/pair_arithmetic.hpp), so entries carry no image.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/common/huge_buffer.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"

namespace haff::md::windows {

// The cells a box covers: `span[k]` consecutive cells along axis k from `first[k]`, wrapping.
template <int D>
struct BoxCells {
  std::array<std::int32_t, D> first{};
  std::array<std::uint8_t, D> span{};
};

template <int D>
class SweptGrid {
 public:
  SweptGrid() = default;
  // Cells as close to `edge` as the box allows (at least one per axis).
  SweptGrid(const Box<D>& box, double edge) {
    if (!(edge > 0.0) || !std::isfinite(edge))
      throw std::invalid_argument(fmt::format("windows: the cell edge must be positive, got {}", edge));
    std::array<std::int32_t, D> count;
    for (int k = 0; k < D; ++k)
      count[k] = static_cast<std::int32_t>(
          std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(box.edge[k] / edge)), 1, 1 << 20));
    init(box, count);
  }
  // Exactly `count` cells per axis (a restored grid).
  SweptGrid(const Box<D>& box, const std::array<std::int32_t, D>& count) { init(box, count); }

  [[nodiscard]] const std::array<std::int32_t, D>& count() const { return count_; }
  [[nodiscard]] const std::array<double, D>& edge() const { return edge_; }
  [[nodiscard]] std::size_t cells() const { return overflow_head_.size(); }
  [[nodiscard]] std::size_t overflow_entries() const { return pool_.size(); }
  [[nodiscard]] std::size_t memory_bytes() const {
    return start_.capacity() * sizeof(std::uint32_t) + entries_.capacity() * sizeof(std::uint32_t) +
           overflow_head_.capacity() * sizeof(std::int32_t) + pool_.capacity() * sizeof(Link);
  }

  // Cells covered by the box [lo, hi] (coordinates need not be folded).
  [[nodiscard]] BoxCells<D> cells_of(const Vec<D>& lo, const Vec<D>& hi) const {
    BoxCells<D> c;
    for (int k = 0; k < D; ++k) {
      const auto a = static_cast<std::int64_t>(std::floor(lo[k] * inverse_edge_[k]));
      const auto b = static_cast<std::int64_t>(std::floor(hi[k] * inverse_edge_[k]));
      const std::int64_t n = count_[k];
      const std::int64_t span = std::min<std::int64_t>({b - a + 1, n, 255});
      std::int64_t f = a % n;
      if (f < 0) f += n;
      c.first[k] = static_cast<std::int32_t>(f);
      c.span[k] = static_cast<std::uint8_t>(span);
    }
    return c;
  }

  // Calls f(linear cell index) for every cell of c.
  template <class F>
  void for_each_cell(const BoxCells<D>& c, F&& f) const {
    if constexpr (D == 2) {
      for (int oy = 0, y = c.first[1]; oy < c.span[1]; ++oy, y = y + 1 == count_[1] ? 0 : y + 1)
        for (int ox = 0, x = c.first[0]; ox < c.span[0]; ++ox, x = x + 1 == count_[0] ? 0 : x + 1)
          f(x + stride_[1] * y);
    } else {
      for (int oz = 0, z = c.first[2]; oz < c.span[2]; ++oz, z = z + 1 == count_[2] ? 0 : z + 1)
        for (int oy = 0, y = c.first[1]; oy < c.span[1]; ++oy, y = y + 1 == count_[1] ? 0 : y + 1) {
          const std::int32_t row = stride_[1] * y + stride_[2] * z;
          for (int ox = 0, x = c.first[0]; ox < c.span[0]; ++ox, x = x + 1 == count_[0] ? 0 : x + 1) f(x + row);
        }
    }
  }

  // Bins every particle's box (cells(i) for i < n) by a counting sort; empties the overflow.
  template <class CellsOf>
  void build(std::size_t n, CellsOf&& cells_of_particle) {
    std::fill(start_.begin(), start_.end(), 0u);
    for (std::size_t i = 0; i < n; ++i) for_each_cell(cells_of_particle(i), [&](std::int32_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entries_.resize(start_.back());
    // start_[c] is used as the fill cursor of cell c, then restored.
    for (std::size_t i = 0; i < n; ++i)
      for_each_cell(cells_of_particle(i),
                    [&](std::int32_t c) { entries_[start_[c]++] = static_cast<std::uint32_t>(i); });
    for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
    start_[0] = 0;
    std::fill(overflow_head_.begin(), overflow_head_.end(), -1);
    pool_.clear();
  }

  // Adds particle i's new box (mid-window).
  void insert(std::uint32_t i, const BoxCells<D>& c) {
    for_each_cell(c, [&](std::int32_t cell) {
      pool_.push_back(Link{i, overflow_head_[static_cast<std::size_t>(cell)]});
      overflow_head_[static_cast<std::size_t>(cell)] = static_cast<std::int32_t>(pool_.size() - 1);
    });
  }

  // Calls f(j) for every entry of every cell of c (a particle may come more than once).
  template <class F>
  void for_each_entry(const BoxCells<D>& c, F&& f) const {
    for_each_cell(c, [&](std::int32_t cell) {
      const auto cs = static_cast<std::size_t>(cell);
      for (std::uint32_t e = start_[cs], end = start_[cs + 1]; e < end; ++e) f(entries_[e]);
      for (std::int32_t l = overflow_head_[cs]; l >= 0; l = pool_[static_cast<std::size_t>(l)].next)
        f(pool_[static_cast<std::size_t>(l)].particle);
    });
  }

  // Linear index of the cell holding the (folded) point x.
  [[nodiscard]] std::int32_t cell_of_point(const Vec<D>& x) const {
    std::int32_t lin = 0;
    for (int k = 0; k < D; ++k) {
      auto c = static_cast<std::int64_t>(std::floor(x[k] * inverse_edge_[k]));
      c = std::clamp<std::int64_t>(c, 0, count_[k] - 1);
      lin += static_cast<std::int32_t>(c) * stride_[k];
    }
    return lin;
  }

  // Checkpoint entries "windows/grid/*": the exact contents, so a restored engine tests the same
  // pairs in the same order.
  void save(StateArrays& s) const {
    s.put("windows/grid/start", std::vector<std::uint64_t>(start_.begin(), start_.end()));
    s.put("windows/grid/entries", std::vector<std::uint64_t>(entries_.begin(), entries_.end()));
    s.put("windows/grid/overflow_head", std::vector<std::int64_t>(overflow_head_.begin(), overflow_head_.end()));
    std::vector<std::int64_t> pool(2 * pool_.size());
    for (std::size_t k = 0; k < pool_.size(); ++k) {
      pool[2 * k] = pool_[k].particle;
      pool[2 * k + 1] = pool_[k].next;
    }
    s.put("windows/grid/overflow", std::move(pool), 2);
  }
  void load(const StateArrays& s, std::size_t particles) {
    const auto& start = s.get<std::uint64_t>("windows/grid/start", start_.size());
    const auto& entries = s.get<std::uint64_t>("windows/grid/entries");
    const auto& head = s.get<std::int64_t>("windows/grid/overflow_head", overflow_head_.size());
    const auto& pool = s.get<std::int64_t>("windows/grid/overflow", 0, 2);
    if (start.back() != entries.size()) throw std::runtime_error("checkpoint: windows/grid/start does not match");
    const auto bad = [&](std::int64_t link) { return link < -1 || link >= static_cast<std::int64_t>(pool.size() / 2); };
    for (std::uint64_t e : entries)
      if (e >= particles) throw std::runtime_error("checkpoint: windows/grid/entries out of range");
    for (std::int64_t h : head)
      if (bad(h)) throw std::runtime_error("checkpoint: windows/grid/overflow_head out of range");
    start_.assign(start.begin(), start.end());
    entries_.assign(entries.begin(), entries.end());
    overflow_head_.assign(head.begin(), head.end());
    pool_.resize(pool.size() / 2);
    for (std::size_t k = 0; k < pool_.size(); ++k) {
      if (pool[2 * k] < 0 || pool[2 * k] >= static_cast<std::int64_t>(particles) || bad(pool[2 * k + 1]))
        throw std::runtime_error("checkpoint: windows/grid/overflow out of range");
      pool_[k] = Link{static_cast<std::uint32_t>(pool[2 * k]), static_cast<std::int32_t>(pool[2 * k + 1])};
    }
  }

 private:
  void init(const Box<D>& box, const std::array<std::int32_t, D>& count) {
    std::int64_t total = 1;
    for (int k = 0; k < D; ++k) {
      const std::int64_t n = count[k];
      if (n < 1 || n > (1 << 20)) throw std::invalid_argument(fmt::format("windows: {} cells along axis {}", n, k));
      count_[k] = static_cast<std::int32_t>(n);
      edge_[k] = box.edge[k] / static_cast<double>(n);
      inverse_edge_[k] = static_cast<double>(n) / box.edge[k];
      stride_[k] = static_cast<std::int32_t>(total);
      total *= n;
    }
    if (total > (std::int64_t{1} << 30))
      throw std::invalid_argument(fmt::format("windows: a grid of {} cells is too large", total));
    start_.assign(static_cast<std::size_t>(total) + 1, 0);
    overflow_head_.assign(static_cast<std::size_t>(total), -1);
  }

  struct Link {
    std::uint32_t particle;
    std::int32_t next;
  };
  std::array<std::int32_t, D> count_{};
  std::array<double, D> edge_{};
  std::array<double, D> inverse_edge_{};
  std::array<std::int32_t, D> stride_{};
  HugeVector<std::uint32_t> start_;    // flat entries of cell c: [start_[c], start_[c + 1])
  HugeVector<std::uint32_t> entries_;  // particle indices, cell by cell
  HugeVector<std::int32_t> overflow_head_;
  std::vector<Link> pool_;
};

}  // namespace haff::md::windows
