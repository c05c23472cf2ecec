#include "theory/temperature_model.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/preconditions.hpp"
#include "theory/collision_frequency.hpp"

namespace haff::theory {

double TemperatureModel::cooling_coefficient() const {
  return eps() / d * cooling_sonine_factor(a2, approximation) * omega_1;
}

double TemperatureModel::collision_coefficient() const {
  return collision_sonine_factor(a2, approximation) * omega_1;
}

double TemperatureModel::eps_tau() const {
  return eps() * cooling_sonine_factor(a2, approximation) / collision_sonine_factor(a2, approximation);
}

void validate(const TemperatureModel& model) {
  require_dimension(model.d);
  require_restitution(model.r);
  require_positive("collision frequency omega_1", model.omega_1);
  require_non_negative("heating rate H", model.heating);
  if (!std::isfinite(model.a2) || std::abs(model.a2) >= 1.0)
    throw std::invalid_argument(fmt::format(
        "Sonine coefficient a2 = {} is outside (-1, 1): the first Sonine correction would not be small", model.a2));
}

TemperatureModel make_temperature_model(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                                        SonineApproximation approximation, A2Source source) {
  validate(gas);
  require_restitution(r);
  TemperatureModel model;
  model.d = gas.d;
  model.r = r;
  model.omega_1 = collision_frequency_unit_temperature(gas);
  model.approximation = approximation;
  model.heating = heating_rate(heating, gas.mass);
  SonineState state = model.heating > 0.0 ? SonineState::white_noise : SonineState::homogeneous_cooling;
  if (source == A2Source::homogeneous_cooling) state = SonineState::homogeneous_cooling;
  if (source == A2Source::white_noise) state = SonineState::white_noise;
  model.a2 = a2_coefficient(gas.d, r, state, approximation);
  return model;
}

}  // namespace haff::theory
