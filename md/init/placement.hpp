#pragma once
// Initial positions: uniform random non-overlapping placement (random sequential addition) and
// lattice placement for densities where random addition jams.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "md/common/box.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// Packing fraction of n spheres (disks) of diameter sigma in the box: n v_d sigma^d / V,
// v_3 = pi/6, v_2 = pi/4.
template <int D>
double packing_fraction(const Box<D>& box, std::size_t n, double sigma);

// How far random placement goes. Random sequential addition saturates at 0.3841 in 3D (Torquato,
// Uche and Stillinger, Phys. Rev. E 74, 061308 (2006)) and 0.5472 in 2D (Hinrichsen, Feder and
// Jossang, J. Stat. Phys. 44, 793 (1986)) and slows sharply well before: random placement is
// accepted up to 0.30 (3D) and 0.45 (2D). The configuration check (md/config/validate.cpp) and the
// placement itself both use beyond_random_placement_limit, so a configuration that passes
// `--check` is never refused by the placement.
double random_placement_limit(int d);
// N v_d sigma^d / V for the box edges, the one expression used by the check and the placement.
double packing_fraction_in_box(int d, double particles, double sigma, std::span<const double> edges);
bool beyond_random_placement_limit(int d, double packing_fraction);

// Uniform random positions with no two closer than sigma, drawn one after the other and rejected
// on overlap (checked over a cell grid, so O(N)). Throws std::invalid_argument when the packing
// fraction is beyond random_placement_limit or placement stalls.
template <int D>
std::vector<Vec<D>> random_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                     std::uint64_t realisation);

// The distance between nearest sites of the lattice that lattice_placement builds for `particles`
// particles in a box of these edges (d = 2 or 3). The placement needs it to be at least sigma; the
// configuration check (md/config/validate.cpp) uses the same function, so that a configuration
// that passes `--check` is never refused by the placement. The square lattice of 2D fits at most
// packing fraction pi/4 (at N = m^2 particles in a square box), the fcc lattice of 3D pi/sqrt(18)
// (at N = 4 m^3 in a cube); other N need a finer lattice and fit less.
double lattice_nearest_distance(int d, std::size_t particles, std::span<const double> edges);
// Whether the lattice's nearest sites are far enough apart for diameter sigma.
bool lattice_fits(double nearest, double sigma);

// Lattice positions: face-centred cubic in 3D (4 sites per cubic cell), square in 2D, with the
// lattice fitted to the box; when there are more sites than particles, a random subset is filled.
// Throws when nearest sites would be closer than sigma.
template <int D>
std::vector<Vec<D>> lattice_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                      std::uint64_t realisation);

}  // namespace haff::md
