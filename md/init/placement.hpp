#pragma once
// Initial positions: uniform random non-overlapping placement (random sequential addition) and
// lattice placement for densities where random addition jams.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/common/box.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// Packing fraction of n spheres (disks) of diameter sigma in the box: n v_d sigma^d / V,
// v_3 = pi/6, v_2 = pi/4.
template <int D>
double packing_fraction(const Box<D>& box, std::size_t n, double sigma);

// Largest packing fraction accepted for random placement. Random sequential addition jams at
// 0.3841 in 3D [Torquato, Uche & Stillinger, PRE 74, 061308 (2006)] and 0.5470 in 2D [Hinrichsen,
// Feder & Jossang, J. Stat. Phys. 44, 793 (1986)] and slows sharply well before; above these
// limits use lattice placement.
template <int D>
constexpr double max_random_packing_fraction = D == 3 ? 0.30 : 0.45;

// Uniform random positions with no two closer than sigma, drawn one after the other and rejected
// on overlap (checked over a cell grid, so O(N)). Throws std::invalid_argument when the packing
// fraction exceeds max_random_packing_fraction or placement stalls.
template <int D>
std::vector<Vec<D>> random_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                     std::uint64_t realisation);

// Lattice positions: face-centred cubic in 3D (4 sites per cubic cell), square in 2D, with the
// lattice fitted to the box; when there are more sites than particles, a random subset is filled.
// Throws when nearest sites would be closer than sigma.
template <int D>
std::vector<Vec<D>> lattice_placement(const Box<D>& box, std::size_t n, double sigma, std::uint64_t seed,
                                      std::uint64_t realisation);

}  // namespace haff::md
