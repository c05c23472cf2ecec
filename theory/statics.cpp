#include "theory/statics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/closed_form/statics.hpp"

namespace haff::theory {

void validate(const Gas& gas) {
  require_dimension(gas.d);
  require_positive("particle mass m", gas.mass);
  require_density(gas.d, gas.n, gas.sigma);
}

double close_packing_fraction(int d) {
  require_dimension(d);
  return closed_form::close_packing_fraction(d);
}

double packing_fraction(int d, double n, double sigma) {
  require_dimension(d);
  if (!(n >= 0.0) || !std::isfinite(n))
    throw std::invalid_argument(fmt::format("number density n = {} must be >= 0", n));
  require_positive("diameter sigma", sigma);
  return closed_form::packing_fraction(d, n, sigma);
}

double packing_fraction(const Gas& gas) {
  return packing_fraction(gas.d, gas.n, gas.sigma);
}

namespace {
void require_fluid_phi(int d, double phi) {
  const double phi_max = close_packing_fraction(d);
  if (!(phi >= 0.0) || !(phi < phi_max))
    throw std::invalid_argument(
        fmt::format("packing fraction phi = {} is outside [0, {:.4f}) (close packing in d = {})", phi, phi_max, d));
}
}  // namespace

double contact_value(int d, double phi) {
  require_fluid_phi(d, phi);
  return closed_form::contact_value(d, phi);
}

double contact_value(const Gas& gas) {
  return contact_value(gas.d, packing_fraction(gas));
}

double contact_value_log_derivative(int d, double phi) {
  require_fluid_phi(d, phi);
  // d ln chi/d phi of the two closed forms above, times phi.
  if (d == 3) return phi * (-0.5 / (1.0 - 0.5 * phi) + 3.0 / (1.0 - phi));
  return phi * (-(7.0 / 16.0) / (1.0 - 7.0 * phi / 16.0) + 2.0 / (1.0 - phi));
}

double compressibility_factor(int d, double phi, double r) {
  require_restitution(r);
  const double chi = contact_value(d, phi);
  return 1.0 + std::pow(2.0, d - 2) * (1.0 + r) * phi * chi;
}

}  // namespace haff::theory
