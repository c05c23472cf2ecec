#include "md/common/box.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace haff::md {

template <int D>
Box<D> cubic_box_for_density(std::size_t n_particles, double number_density) {
  if (n_particles == 0) throw std::invalid_argument("the particle number N must be positive");
  if (!(number_density > 0.0) || !std::isfinite(number_density))
    throw std::invalid_argument(fmt::format("the number density n must be a positive number, got {}", number_density));
  Box<D> box;
  const double L = std::pow(static_cast<double>(n_particles) / number_density, 1.0 / D);
  box.edge.fill(L);
  return box;
}

template Box<2> cubic_box_for_density<2>(std::size_t, double);
template Box<3> cubic_box_for_density<3>(std::size_t, double);

}  // namespace haff::md
