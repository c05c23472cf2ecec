#pragma once
// What both event-driven schemes (the cell engine, md/edmd/engine.hpp, and the windowed one,
// md/edmd/windows/engine.hpp) are built with and report beyond md::Counters.

#include <cstdint>
#include <limits>

#include "md/edmd/particles.hpp"

namespace haff::md {

struct EngineOptions {
  // Cells: the cell edge; 0 picks default_cell_edge() for the density.
  double cell_edge = 0.0;
  // Cells: sort the particle arrays by cell every this many events per particle (0: never). Keeps
  // the particles of neighbouring cells close in memory; matters for large N (docs/engine.md).
  double reorder_events_per_particle = 20.0;
  // Debug: check for overlapping pairs every this many events (0: never); throws on overlap.
  std::uint64_t overlap_check_every = 0;
  // Inelastic-collapse detection (md/edmd/collapse.hpp).
  std::uint32_t collapse_block = 4096;
  double collapse_ratio = 1e-9;
};

// Smallest separation found by an engine's check_overlaps().
struct OverlapReport {
  double min_distance = std::numeric_limits<double>::infinity();
  std::uint32_t id_i = no_particle, id_j = no_particle;
  bool overlapping = false;
};

}  // namespace haff::md
