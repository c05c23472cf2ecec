#pragma once
// Which event-driven scheme a run uses (engine.scheme): decided from the configuration alone, so
// that the run driver (md/run/engine_types.hpp) and the configuration check (md/config/validate.cpp,
// which applies each scheme's limits) agree.

#include <cstdint>

#include "md/config/config.hpp"

namespace haff::md::config {

// engine.scheme = "auto" (the default) takes the windowed scheme for dilute, large systems and cells
// otherwise. Measured side by side (docs/engine.md, "Windowed scheme"): at packing fraction 0.0105
// (n = 0.02) windows are 1.6-2.0x faster at N = 10^5 and 5x10^5 and 0.8-0.97x at N = 10^4; at
// packing fraction 0.05, 0.1 and 0.3 (N = 10^5) they were 0.58x, 0.35x and 0.27x.
inline constexpr double windows_below_packing_fraction = 0.02;
inline constexpr std::int64_t windows_from_particles = 50000;

[[nodiscard]] inline bool uses_windows(const RunConfig& c) {
  switch (c.engine.scheme) {
    case EngineScheme::cells:
      return false;
    case EngineScheme::windows:
      return true;
    case EngineScheme::automatic:
      break;
  }
  return c.system.packing_fraction() < windows_below_packing_fraction && c.system.N >= windows_from_particles;
}

}  // namespace haff::md::config
