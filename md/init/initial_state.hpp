#pragma once
// Builds an InitialState (md/common/initial_state.hpp) from the usual parameters: N particles in a cubic box at number
// density n, random or lattice placement, velocities drawn i.i.d. and scaled to T0.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "md/common/box.hpp"
#include "md/common/enumerations.hpp"
#include "md/common/initial_state.hpp"
#include "md/init/placement.hpp"
#include "md/init/velocities.hpp"

namespace haff::md {

// Number density of packing fraction phi: phi / (v_d sigma^d), v_3 = pi/6, v_2 = pi/4.
template <int D>
double number_density_for_packing_fraction(double phi, double sigma);

template <int D>
InitialState<D> make_initial_state(const Box<D>& box, std::size_t n, double sigma, double mass, Placement placement,
                                   VelocityDistribution velocities, double T0, std::uint64_t seed,
                                   std::uint64_t realisation);

// Cubic box at number density n.
template <int D>
InitialState<D> make_initial_state(std::size_t n, double number_density, Placement placement = Placement::random,
                                   double T0 = 1.0, std::uint64_t seed = 1, std::uint64_t realisation = 0,
                                   VelocityDistribution velocities = VelocityDistribution::gaussian, double sigma = 1.0,
                                   double mass = 1.0) {
  return make_initial_state<D>(cubic_box_for_density<D>(n, number_density), n, sigma, mass, placement, velocities, T0,
                               seed, realisation);
}

}  // namespace haff::md
