#pragma once
// What the kinetic theory needs to know about a run, read off its configuration, and the
// predictions the checks share (temperature history, a2 of the state). Every prediction is
// computed here from theory/ at run time.

#include <vector>

#include "md/config/config.hpp"
#include "theory/heating.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"
#include "theory/temperature_model.hpp"
#include "theory/temperature_ode.hpp"
#include "theory/vacf.hpp"

namespace haff::validation {

// The stationary state whose a2 a prediction uses.
enum class GasState {
  elastic,      // r = 1, no heating: Maxwell-Boltzmann (a2 = 0 in the thermodynamic limit)
  cooling,      // free cooling: the homogeneous cooling state
  white_noise,  // the white-noise thermostat's steady state
};

struct TheoryInputs {
  theory::Gas gas;
  double r = 1.0;
  theory::WhiteNoiseHeating heating;  // amplitude 0 without a thermostat
  double T0 = 1.0;                    // temperature when production starts (the elastic phase keeps it)
  long long N = 0;
  std::vector<double> box;  // edges
  GasState state = GasState::elastic;
  [[nodiscard]] bool heated() const { return heating.amplitude > 0.0; }
  [[nodiscard]] double min_edge() const;
};

TheoryInputs theory_inputs(const md::config::RunConfig& config);
const char* to_string(GasState s);
GasState parse_gas_state(const std::string& text);  // "elastic", "cooling", "white_noise"

// a2 of a state: 0 for elastic, van Noije-Ernst / Brilliantov-Poeschel otherwise.
double state_a2(const TheoryInputs& in, GasState state, theory::SonineApproximation approximation);

// The temperature model of the run with the a2 of `state` (constant a2).
theory::TemperatureModel temperature_model(const TheoryInputs& in, GasState state,
                                           theory::SonineApproximation approximation);

// T, t and a2 at the requested tau (any order; duplicates allowed), from CVODE. With `relaxing`,
// a2 starts at `a2_initial` (0: the Maxwellian the elastic equilibration leaves) and follows its
// moment equation; otherwise a2 is the state's constant.
theory::TemperatureHistory temperature_history(const TheoryInputs& in, GasState state,
                                               theory::SonineApproximation approximation, std::vector<double> taus,
                                               bool relaxing, double a2_initial = 0.0);

theory::SonineApproximation parse_approximation(const std::string& text);  // maxwellian, linear, nonlinear
theory::VacfModel parse_vacf_model(const std::string& text);               // hard_spheres, maxwell
theory::VacfSonineClosure parse_closure(const std::string& text);          // none, standard, modified

}  // namespace haff::validation
