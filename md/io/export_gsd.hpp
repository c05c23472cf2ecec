#pragma once
// GSD, HOOMD-blue's trajectory format (file layer 2.0, HOOMD schema 1.4), which OVITO and
// MDAnalysis also read. Debian has no C library for it (only the Python module), and the file
// layer is small: a 256-byte header, the data chunks, a list of chunk names and an index of
// (frame, name, location, shape, type) entries (https://gsd.readthedocs.io, "File layer").
//
// Per snapshot: configuration/{step, dimensions, box}, particles/{N, position, velocity, image,
// typeid, types, mass, diameter} and log/haff/{time, <observable>...}: the production time t and
// the observables of the frame itself (md/io/frame_observables.hpp: tau, collisions, temperature,
// kinetic_energy, velocity_moments, sonine_coefficients), float64, a vector observable as N
// values. HOOMD's box is centred on the origin,
// so a position x in haff's box [0, L) becomes x - L/2, with the periodic image that undoes the
// wrapping in particles/image. HOOMD stores positions and velocities in single precision.

#include <filesystem>

#include "md/io/snapshot_file.hpp"

namespace haff::md::io {

// Writes `path` atomically (AtomicOutput: refuses an existing file unless `force`).
void export_gsd(const SnapshotFile& s, const std::filesystem::path& path, bool force);

}  // namespace haff::md::io
