#pragma once
// Checks of a realisation state read back from a checkpoint, before a run continues from it: a
// checkpoint edited or damaged in a way its checksums cannot see (e.g. rewritten by another
// program) must not resume silently into wrong results.
//  - every position, velocity and local time is finite;
//  - EDMD: every position lies in the box, and no two particles overlap once moved to the common
//    time (an O(N) pass over a cell grid, cells at least sigma wide);
//  - the state has the particle count and dimension of the configuration.

#include <cstdint>

#include "md/common/state_arrays.hpp"
#include "md/config/config.hpp"
#include "md/observers/snapshots.hpp"

namespace haff::md::run {

// Throws std::runtime_error naming the realisation, the entry and the particle at fault.
void check_resumed_state(const config::RunConfig& config, std::int64_t realisation, const StateArrays& state);

// The same for a stored particle snapshot of the first realisation: finite values, positions in
// the box (EDMD).
void check_snapshot(const config::RunConfig& config, std::size_t frame, const Snapshot& snapshot);

}  // namespace haff::md::run
