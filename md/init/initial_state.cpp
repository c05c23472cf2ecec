#include "md/init/initial_state.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/closed_form/statics.hpp"

namespace haff::md {

template <int D>
double number_density_for_packing_fraction(double phi, double sigma) {
  if (!(phi > 0.0 && phi < 1.0))
    throw std::invalid_argument(fmt::format("the packing fraction phi must lie in (0, 1), got {}", phi));
  return theory::closed_form::number_density(D, phi, sigma);
}

template <int D>
InitialState<D> make_initial_state(const Box<D>& box, std::size_t n, double sigma, double mass, Placement placement,
                                   VelocityDistribution velocities, double T0, std::uint64_t seed,
                                   std::uint64_t realisation) {
  InitialState<D> s;
  s.box = box;
  s.sigma = sigma;
  s.mass = mass;
  s.positions = placement == Placement::random ? random_placement<D>(box, n, sigma, seed, realisation)
                                               : lattice_placement<D>(box, n, sigma, seed, realisation);
  s.velocities = draw_velocities<D>(n, velocities, T0, mass, seed, realisation);
  return s;
}

template double number_density_for_packing_fraction<2>(double, double);
template double number_density_for_packing_fraction<3>(double, double);
template InitialState<2> make_initial_state<2>(const Box<2>&, std::size_t, double, double, Placement,
                                               VelocityDistribution, double, std::uint64_t, std::uint64_t);
template InitialState<3> make_initial_state<3>(const Box<3>&, std::size_t, double, double, Placement,
                                               VelocityDistribution, double, std::uint64_t, std::uint64_t);

}  // namespace haff::md
