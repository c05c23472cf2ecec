#pragma once
// Initial positions: uniform random non-overlapping placement (random sequential addition) and
// lattice placement for densities where random addition jams.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/box.hpp"
#include "md/vec.hpp"

namespace haff::md {

// Packing fraction of n spheres (disks) of diameter sigma in the box: n v_d sigma^d / V,
// v_3 = pi/6, v_2 = pi/4.
template <int D>
double packing_fraction(const Box<D>& box, std::size_t n, double sigma);

// Uniform random positions with no two closer than sigma, drawn one after the other and rejected
// on overlap (checked over a cell grid, so O(N)). Throws std::invalid_argument when the packing
// fraction is beyond config::random_placement_limit (md/config/validate.hpp) or placement stalls.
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
