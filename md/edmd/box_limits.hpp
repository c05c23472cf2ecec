#pragma once
// The smallest periodic box each event-driven scheme can run, shared by the engines and the
// configuration check (md/config/validate.cpp), so that a configuration that passes `--check` is
// never refused by the engine it runs on.
//  - cells (md/edmd/cells.hpp): at least 3 cells per axis, each no smaller than sigma (with a
//    relative margin of 1e-9 that absorbs round-off), so that the 3^d neighbour cells are distinct;
//  - windows (md/edmd/windows/engine.hpp): every edge longer than 2.5 sigma.

namespace haff::md {

inline constexpr double cell_grid_min_edge_margin = 1e-9;

[[nodiscard]] inline bool box_edge_fits_cells(double edge, double sigma) {
  return edge >= 3.0 * sigma * (1.0 + cell_grid_min_edge_margin);
}

[[nodiscard]] inline bool box_edge_fits_windows(double edge, double sigma) {
  return edge > 2.5 * sigma;
}

}  // namespace haff::md
