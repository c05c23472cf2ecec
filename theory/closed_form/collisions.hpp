#pragma once
// The Enskog collision frequency and mean free path of a Maxwellian gas in closed form,
// header-only (see statics.hpp for why).

#include <cmath>
#include <numbers>

#include "theory/closed_form/statics.hpp"

namespace haff::theory::closed_form {

// Collision frequency per particle at T = 1 (Enskog, Maxwellian velocities):
// omega_1 = 2 pi^((d-1)/2) / Gamma(d/2) chi n sigma^(d-1) / sqrt(m), i.e. 4 sqrt(pi) chi n sigma^2
// in 3D and 2 sqrt(pi) chi n sigma in 2D; at temperature T it is omega_1 sqrt(T).
inline double collision_frequency_at_unit_temperature(int d, double n, double sigma, double mass) {
  const double chi = contact_value(d, packing_fraction(d, n, sigma));
  const double prefactor =
      d == 3 ? 4.0 * std::sqrt(std::numbers::pi) * sigma * sigma : 2.0 * std::sqrt(std::numbers::pi) * sigma;
  return prefactor * chi * n / std::sqrt(mass);
}

// Mean free path of the Maxwellian gas, mean speed over collision frequency (independent of T):
// <|v|> = sqrt(8T/(pi m)) and l = 1/(sqrt(2) pi chi n sigma^2) in 3D; <|v|> = sqrt(pi T/(2m)) and
// l = 1/(2 sqrt(2) chi n sigma) in 2D.
inline double mean_free_path(int d, double n, double sigma) {
  const double chi = contact_value(d, packing_fraction(d, n, sigma));
  return d == 3 ? 1.0 / (std::sqrt(2.0) * std::numbers::pi * n * sigma * sigma * chi)
                : 1.0 / (2.0 * std::sqrt(2.0) * n * sigma * chi);
}

}  // namespace haff::theory::closed_form
