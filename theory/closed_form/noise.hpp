#pragma once
// The white-noise thermostat's kick variance and heating rate, header-only (see statics.hpp).

#include <cstddef>

namespace haff::theory::closed_form {

// Variance s^2 of a kick component xi uniform on [-1/2, 1/2]: 1/12.
inline constexpr double uniform_noise_variance = 1.0 / 12.0;

// Heating rate dT/dt = A s^2 (1 - 1/N) of kicks with uniform components (m = 1): the centre-of-mass
// removal takes the fraction 1/N. Written as A / 12 rather than A s^2 so that it is the same
// double as the one the kick interval defaults were measured with (paper/dt_study.md).
inline double uniform_heating_rate(double A, std::size_t N) {
  return A / 12.0 * (1.0 - 1.0 / static_cast<double>(N));
}

}  // namespace haff::theory::closed_form
