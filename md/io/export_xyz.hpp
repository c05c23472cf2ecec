#pragma once
// Extended XYZ (the dialect of ASE and OVITO): one block per snapshot, with the periodic cell in
// `Lattice`, the columns in `Properties` (species, pos, velo, momenta, masses, radius) and the
// snapshot's time, tau and step as further keys, with the frame's own temperature,
// kinetic_energy, velocity_moments and sonine_coefficients (md/io/frame_observables.hpp). ASE takes velocities from
// momenta and masses (atoms.get_velocities() = momenta / masses; it reads `velo` as an unnamed array), OVITO from velo:
// both are written. Positions are wrapped into [0, L); 2D runs get z = 0 and a third cell vector of length sigma with
// pbc "T T F". Numbers are written with 17 significant digits, so they read back as the same doubles. The species is X,
// the dummy element of ASE (atomic number 0), a name OVITO takes as a particle type.

#include <filesystem>
#include <ostream>

#include "md/io/snapshot_file.hpp"

namespace haff::md::io {

void write_xyz(const SnapshotFile& s, std::ostream& out);
// Writes `path` atomically (AtomicOutput: refuses an existing file unless `force`).
void export_xyz(const SnapshotFile& s, const std::filesystem::path& path, bool force);

}  // namespace haff::md::io
