#pragma once
// An H5MD file for MDAnalysis (2.x, MDAnalysis.coordinates.H5MD): the snapshots of a result file
// with the observables of each frame where that reader looks for them. Its H5MDReader takes the
// first group under /particles and copies observables/<key>/value[frame] of every key into
// ts.data, so here every observable is sampled at the frames (md/io/frame_observables.hpp): frame
// k of ts.data holds the temperature of the particles of frame k. (The result file itself cannot
// serve it: its observables are ensemble means on the tau grid, which MDAnalysis would pair with
// the frames by index; and its reduced unit strings make MDAnalysis refuse the file outright.)
//
//   /h5md                        version [1, 1], author, creator
//   /particles/trajectory        the name MDAnalysis' own writer uses (its minimal topology reads it)
//       box                      dimension = 3, boundary = periodic; edges/{step, time, value[F][3][3]}
//       position, velocity       {step[F], time[F], value[F][N][3]}, compressed; no unit attributes
//   /observables/<name>          {step[F], time[F], value[F][...]}, + description, units, components
//   /parameters/config_toml      the run's configuration; + source (the result file), realisation
//
// Box edges are 3 x 3 matrices (MDAnalysis reads a d-vector as an invalid box) and nothing carries
// an H5MD unit: MDAnalysis refuses unit strings it does not know, and reduced units have no
// conversion to its angstrom and picosecond, so the file is opened with convert_units=False.
// MDAnalysis reads 3D boxes only: a 2D run is refused with a message naming the other formats.

#include <filesystem>

#include "md/io/snapshot_file.hpp"

namespace haff::md::io {

// Writes `path` atomically (AtomicOutput: refuses an existing file unless `force`).
void export_h5md(const SnapshotFile& s, const std::filesystem::path& path, bool force);

}  // namespace haff::md::io
