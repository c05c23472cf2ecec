#pragma once
// Synthetic ensemble results for testing the harness itself: for any run configuration, every
// series it asks for, shaped exactly as the observers write them (docs/output.md), with values
// drawn around the kinetic-theory prediction: T(tau) and t(tau) from the temperature ODE (a2
// relaxing from 0), a2, the pressure of the Enskog equation of state, histograms drawn from the
// exact finite-N Maxwell-Boltzmann marginal (elastic) or the first-Sonine distribution, and
// Cbar = exp(-gamma lag) with gamma the exact initial slope (modified closure). Noise has the
// size of an N-particle system's fluctuations and is correlated along each curve (AR(1)), so the
// estimators' handling of correlated points is exercised. Above the critical length a shear flow
// grows at the predicted rate. Biases can be injected to check that the harness catches them.
//
// These numbers are not simulations: a report made from them says so on every page.

#include <cstdint>

#include "md/config/config.hpp"
#include "md/io/results.hpp"
#include "validation/simulator.hpp"

namespace haff::validation {

struct SyntheticOptions {
  double noise = 1.0;      // scale of every fluctuation (0: the exact predictions)
  std::uint64_t salt = 0;  // changes every stream (repetitions with the same configuration)
  // Systematic errors, relative unless stated: the cooling rate per collision, the autocorrelation
  // decay rate, the collision frequency, Z - 1, a2 (absolute), T (steady and elastic states).
  double cooling_rate_bias = 0.0;
  double vacf_rate_bias = 0.0;
  double collision_rate_bias = 0.0;
  double pressure_bias = 0.0;
  double a2_bias = 0.0;
  double temperature_bias = 0.0;
  bool clustering = true;  // grow a shear flow in boxes above the critical length
};

md::io::EnsembleResults synthesise(const md::config::RunConfig& config, const SyntheticOptions& options = {});

// A simulator that synthesises, with every capability whose configuration keys exist
// (solver.edmd, the white-noise thermostats); marked synthetic.
Simulator synthetic_simulator(SyntheticOptions options = {});

}  // namespace haff::validation
