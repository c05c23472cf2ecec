#include "theory/heating.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "theory/preconditions.hpp"

namespace haff::theory {

double heating_rate(const WhiteNoiseHeating& heating, double mass) {
  require_non_negative("noise amplitude A", heating.amplitude);
  require_positive("noise variance s^2", heating.noise_variance);
  require_positive("particle mass m", mass);
  if (heating.particles < 0 || heating.particles == 1)
    throw std::invalid_argument(
        fmt::format("particle number N = {} is invalid: use N >= 2 (or 0 for the thermodynamic limit); with N = 1 the "
                    "centre-of-mass removal takes away all the heat",
                    heating.particles));
  const double com = heating.particles == 0 ? 1.0 : 1.0 - 1.0 / static_cast<double>(heating.particles);
  return mass * heating.amplitude * heating.noise_variance * com;
}

}  // namespace haff::theory
