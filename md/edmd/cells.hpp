#pragma once
// Cell grid over the periodic box. Cells are rectangular with edge >= sigma, so two particles can
// touch only if their cells are neighbours (differ by at most one in each coordinate, periodically).
// A particle's cell is topological: it changes only at a crossing event, by exactly one step, never
// by recomputing floor(x / edge), so round-off in x can never make a pair invisible.

#include <array>
#include <cstdint>
#include <string>

#include "md/common/box.hpp"

namespace haff::md {

template <int D>
struct CellGrid {
  std::array<std::int32_t, D> count{};  // cells per dimension, >= 3
  std::array<double, D> edge{};         // cell edge per dimension
  std::array<double, D> inverse_edge{};
  std::array<double, D> box_edge{};

  // Grid whose cells are as close as possible to `target_edge` but no smaller than sigma (with a
  // relative margin of 1e-9 that absorbs round-off in positions) and at least 3 per dimension so the
  // 3^D neighbour cells are distinct. Throws std::invalid_argument naming the problem otherwise.
  static CellGrid make(const Box<D>& box, double sigma, double target_edge);

  [[nodiscard]] std::int64_t total() const {
    std::int64_t n = 1;
    for (int k = 0; k < D; ++k) n *= count[k];
    return n;
  }
  [[nodiscard]] std::int32_t linear(const std::array<std::int32_t, D>& c) const {
    if constexpr (D == 2) return c[0] + count[0] * c[1];
    return c[0] + count[0] * (c[1] + count[1] * c[2]);
  }
  // Cell containing coordinate x along k (used only at construction; clamped into range).
  [[nodiscard]] std::int32_t coordinate_of(double x, int k) const;
  // Lower and upper boundary of cell coordinate c along k. The last cell ends exactly at the box edge.
  [[nodiscard]] double lower(std::int32_t c, int k) const { return c * edge[k]; }
  [[nodiscard]] double upper(std::int32_t c, int k) const {
    return c + 1 == count[k] ? box_edge[k] : (c + 1) * edge[k];
  }
};

// Cell edge, in units of sigma, that minimises the cost per collision at number density n (in
// sigma^-d). Crossings per collision fall like 1/edge while pair checks per crossing grow like
// n edge^(d-1)... so the optimum keeps a roughly fixed number of particles per cell; the constant
// is measured (docs/engine.md, "Cell size").
template <int D>
double default_cell_edge(double number_density, double sigma);

}  // namespace haff::md
