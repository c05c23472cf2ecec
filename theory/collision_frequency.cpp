#include "theory/collision_frequency.hpp"

#include <cmath>
#include <numbers>

#include "theory/closed_form/collisions.hpp"

namespace haff::theory {

double collision_frequency_unit_temperature(const Gas& gas) {
  validate(gas);
  return closed_form::collision_frequency_at_unit_temperature(gas.d, gas.n, gas.sigma, gas.mass);
}

double collision_frequency_maxwellian(const Gas& gas, double T) {
  require_positive("temperature T", T);
  return collision_frequency_unit_temperature(gas) * std::sqrt(T);
}

double collision_frequency(const Gas& gas, double T, double a2, SonineApproximation approximation) {
  return collision_frequency_maxwellian(gas, T) * collision_sonine_factor(a2, approximation);
}

double mean_free_time(const Gas& gas, double T, double a2, SonineApproximation approximation) {
  return 1.0 / collision_frequency(gas, T, a2, approximation);
}

double mean_speed_maxwellian(const Gas& gas, double T) {
  validate(gas);
  require_positive("temperature T", T);
  const double d = gas.d;
  return std::sqrt(2.0 * T / gas.mass) * std::tgamma(0.5 * (d + 1.0)) / std::tgamma(0.5 * d);
}

double mean_free_path(const Gas& gas, double a2, SonineApproximation approximation) {
  const double speed_factor = approximation == SonineApproximation::maxwellian ? 1.0 : mean_speed_sonine_factor(a2);
  return mean_speed_maxwellian(gas, 1.0) * speed_factor / collision_frequency(gas, 1.0, a2, approximation);
}

}  // namespace haff::theory
