#include "theory/preconditions.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/statics.hpp"

namespace haff::theory {

void require_dimension(int d) {
  if (d != 2 && d != 3)
    throw std::invalid_argument(
        fmt::format("dimension d = {} is not supported: haff's kinetic theory covers d = 2 and d = 3", d));
}

void require_restitution(double r) {
  if (!std::isfinite(r) || !(r > 0.0) || !(r <= 1.0))
    throw std::invalid_argument(fmt::format(
        "restitution coefficient r = {} is outside (0, 1]: r = 1 is elastic, r > 1 creates energy and r <= 0 "
        "is not a collision of smooth hard spheres",
        r));
}

void require_positive(std::string_view name, double value) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw std::invalid_argument(fmt::format("{} = {} must be a finite number > 0", name, value));
}

void require_non_negative(std::string_view name, double value) {
  if (!std::isfinite(value) || !(value >= 0.0))
    throw std::invalid_argument(fmt::format("{} = {} must be a finite number >= 0", name, value));
}

void require_density(int d, double n, double sigma) {
  require_dimension(d);
  require_positive("number density n", n);
  require_positive("diameter sigma", sigma);
  const double phi = packing_fraction(d, n, sigma);
  const double phi_max = close_packing_fraction(d);
  // A density at close packing up to the round-off of phi's and phi_max's closed forms (which
  // differ in the last bit for n = sqrt(2) in 3D, say) is close packing: no fluid either.
  if (!(phi < phi_max * (1.0 - 1e-12)))
    throw std::invalid_argument(
        fmt::format("number density n = {} gives packing fraction phi = {}, at or above close packing {} in d = {}: "
                    "no fluid state exists there",
                    n, phi, phi_max, d));
}

}  // namespace haff::theory
