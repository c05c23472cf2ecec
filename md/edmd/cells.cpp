#include "md/edmd/cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "md/edmd/box_limits.hpp"

namespace haff::md {

template <int D>
CellGrid<D> CellGrid<D>::make(const Box<D>& box, double sigma, double target_edge) {
  if (!(sigma > 0.0)) throw std::invalid_argument(fmt::format("the diameter sigma must be positive, got {}", sigma));
  const double min_edge = sigma * (1.0 + cell_grid_min_edge_margin);
  CellGrid grid;
  for (int k = 0; k < D; ++k) {
    const double L = box.edge[k];
    if (!box_edge_fits_cells(L, sigma))
      throw std::invalid_argument(fmt::format(
          "box edge {} along axis {} is shorter than 3 diameters ({}): too small for the cell grid", L, k, 3 * sigma));
    auto n = static_cast<std::int64_t>(std::floor(L / std::max(target_edge, min_edge)));
    while (n > 3 && L / static_cast<double>(n) < min_edge) --n;
    n = std::max<std::int64_t>(n, 3);
    if (n > (1 << 20)) n = 1 << 20;
    grid.count[k] = static_cast<std::int32_t>(n);
    grid.edge[k] = L / static_cast<double>(n);
    grid.inverse_edge[k] = static_cast<double>(n) / L;
    grid.box_edge[k] = L;
  }
  if (grid.total() > (std::int64_t{1} << 31) - 1)
    throw std::invalid_argument(fmt::format("cell grid of {} cells is too large", grid.total()));
  return grid;
}

template <int D>
std::int32_t CellGrid<D>::coordinate_of(double x, int k) const {
  auto c = static_cast<std::int64_t>(std::floor(x * inverse_edge[k]));
  c = std::clamp<std::int64_t>(c, 0, count[k] - 1);
  // floor(x / edge) can be off by one from the boundaries lower()/upper() near a boundary.
  if (x < lower(static_cast<std::int32_t>(c), k) && c > 0) --c;
  if (x >= upper(static_cast<std::int32_t>(c), k) && c + 1 < count[k]) ++c;
  return static_cast<std::int32_t>(c);
}

template <int D>
double default_cell_edge(double number_density, double sigma) {
  // Measured optimum: about 0.3 particles per cell in 3D at n = 0.02 (edge 2.5 sigma), and the
  // same occupancy keeps the optimum at other densities until the edge reaches sigma.
  const double particles_per_cell = D == 3 ? 0.3 : 0.3;
  const double edge = std::pow(particles_per_cell / number_density, 1.0 / D);
  return std::max(edge, sigma);
}

template struct CellGrid<2>;
template struct CellGrid<3>;
template double default_cell_edge<2>(double, double);
template double default_cell_edge<3>(double, double);

}  // namespace haff::md
