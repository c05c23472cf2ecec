#pragma once
// The units of the transport coefficients and of uniform shear flow, header-only (see statics.hpp
// for why): the elastic first-Sonine shear viscosity of the dilute gas and the reference collision
// frequency nu_0 = n T / eta_0 (docs/theory.md sections 7 and 15).

#include <cmath>
#include <numbers>

namespace haff::theory::closed_form {

// eta_0 = (d+2) Gamma(d/2) / (8 pi^((d-1)/2)) sqrt(m T)/sigma^(d-1): (5/(16 sigma^2)) sqrt(m T/pi) in 3D,
// (1/(2 sigma)) sqrt(m T/pi) in 2D.
inline double elastic_shear_viscosity(int d, double sigma, double mass, double T) {
  const double dd = d;
  return (dd + 2.0) * std::tgamma(0.5 * dd) / (8.0 * std::pow(std::numbers::pi, 0.5 * (dd - 1.0))) *
         std::sqrt(mass * T) / std::pow(sigma, dd - 1.0);
}

// nu_0 = n T / eta_0: (16/5) sqrt(pi) n sigma^2 sqrt(T/m) in 3D, 2 sqrt(pi) n sigma sqrt(T/m) in 2D.
inline double reference_collision_frequency(int d, double n, double sigma, double mass, double T) {
  return n * T / elastic_shear_viscosity(d, sigma, mass, T);
}

}  // namespace haff::theory::closed_form
