#pragma once
// The observables of each particle snapshot, measured on the snapshot itself by the run's own
// recorders (md/observers/registry.hpp): what the exporters write next to the frames, so that a
// reader that pairs frames with observables (MDAnalysis' ts.data, a GSD log) shows the numbers of
// the particles it shows. The ensemble means under /observables are another thing (a mean over
// realisations, on their own grid) and are not what a frame is paired with.
//
// Only observables that are functions of the positions and velocities of one frame are measured:
// tau, collisions, temperature, kinetic_energy, velocity_moments and sonine_coefficients.
// collision_rate and pressure are averages over an interval, and the spins of rough particles
// are not in the snapshots.

#include <cstddef>
#include <string>
#include <vector>

#include "md/io/snapshot_file.hpp"

namespace haff::md::io {

struct FrameObservable {
  std::string name;                      // as in sampling.observables
  std::vector<std::size_t> value_shape;  // of one frame: {} scalar, {3}
  std::vector<double> values;            // [frames][value_shape...]
  std::string description, units, components;
};

// The names above, in that order.
const std::vector<std::string>& frame_observable_names();

// Each of frame_observable_names() at every frame of `s`.
std::vector<FrameObservable> frame_observables(const SnapshotFile& s);

}  // namespace haff::md::io
