#include <stdexcept>

#include "theory/queries/queries.hpp"

namespace haff::theory::queries {

Gas GasInputs::gas() const {
  Gas g{d, n, sigma, mass};
  validate(g);
  return g;
}

WhiteNoiseHeating GasInputs::heating() const {
  return {A, noise_variance, N};
}

SonineApproximation GasInputs::approximation() const {
  if (sonine == "none") return SonineApproximation::maxwellian;
  if (sonine == "linear") return SonineApproximation::linear;
  if (sonine == "nonlinear") return SonineApproximation::nonlinear;
  throw std::invalid_argument("--sonine " + sonine + " is not one of none, linear, nonlinear");
}

nlohmann::json GasInputs::inputs() const {
  return {{"d", d},
          {"n", n},
          {"sigma", sigma},
          {"mass", mass},
          {"A", A},
          {"N", N},
          {"noise_variance", noise_variance},
          {"sonine", sonine}};
}

}  // namespace haff::theory::queries
