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

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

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

// The biases by name, as `haff validate --synthetic-bias NAME=VALUE` and
// haff.validate(synthetic_bias={NAME: VALUE}) take them.
struct SyntheticBias {
  const char* name;
  double SyntheticOptions::*member;
};
inline constexpr std::array<SyntheticBias, 6> synthetic_biases{
    {{"cooling_rate", &SyntheticOptions::cooling_rate_bias},
     {"vacf_rate", &SyntheticOptions::vacf_rate_bias},
     {"collision_rate", &SyntheticOptions::collision_rate_bias},
     {"pressure", &SyntheticOptions::pressure_bias},
     {"a2", &SyntheticOptions::a2_bias},
     {"temperature", &SyntheticOptions::temperature_bias}}};
// The bias of `options` named `name`, or nullptr when there is none.
double* synthetic_bias(SyntheticOptions& options, std::string_view name);
// The names, "cooling_rate, vacf_rate, ...", for messages.
std::string synthetic_bias_names();

md::io::EnsembleResults synthesise(const md::config::RunConfig& config, const SyntheticOptions& options = {});

// A simulator that synthesises, with the capabilities it can draw for (solver.edmd and every
// thermostat, capability::thermostats()); marked synthetic.
Simulator synthetic_simulator(SyntheticOptions options = {});

}  // namespace haff::validation
