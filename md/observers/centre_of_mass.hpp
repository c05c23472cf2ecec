#pragma once
// Velocities in the centre-of-mass frame, the frame every velocity observable is measured in.
// In free cooling the total momentum is zero up to round-off; a thermostat that kicks particles
// independently makes it drift, and then the frame matters.

#include <cstddef>
#include <type_traits>

#include "md/common/vec.hpp"
#include "md/common/view.hpp"

namespace haff::md {

// V = (1/N) sum_i v_i, summed in memory order; with species the mass-averaged velocity
// u = sum_i m_i v_i / sum_i m_i, the frame of a mixture's temperatures.
template <int D>
[[nodiscard]] Vec<D> mean_velocity(const View<D>& view) {
  Vec<D> V{};
  if (view.has_species()) {
    double M = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const double m = view.mass(i);
      for (int k = 0; k < D; ++k) V[k] += m * view.velocity(i)[k];
      M += m;
    }
    for (int k = 0; k < D; ++k) V[k] /= M;
    return V;
  }
  for (std::size_t i = 0; i < view.size(); ++i)
    for (int k = 0; k < D; ++k) V[k] += view.velocity(i)[k];
  for (int k = 0; k < D; ++k) V[k] /= static_cast<double>(view.size());
  return V;
}

// v_i - V.
template <int D>
[[nodiscard]] Vec<D> relative_velocity(const View<D>& view, std::size_t i, const std::type_identity_t<Vec<D>>& V) {
  Vec<D> c;
  for (int k = 0; k < D; ++k) c[k] = view.velocity(i)[k] - V[k];
  return c;
}

}  // namespace haff::md
