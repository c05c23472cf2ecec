#pragma once
// The kinetic-theory parameters a run configuration fixes: what `haff theory ... --config FILE`
// and haff.theory.*(config=...) take from it, so that a comparison with a run never silently
// uses the command line's defaults (the seed paper's heated gas of 500,000 particles).

#include <optional>
#include <string>
#include <vector>

#include "md/config/config.hpp"
#include "theory/queries/queries.hpp"

namespace haff::validation {

struct RunTheoryParameters {
  // d, n (N/V, also for a box that is not a cube), sigma, mass, N; A from the white-noise
  // thermostat (0 without one: free cooling) and its kick variance; sonine keeps its default.
  theory::queries::GasInputs gas;
  double r = 1.0;                 // production.r
  double T0 = 1.0;                // initial.T0 (the elastic equilibration keeps it: the production start)
  std::vector<double> box;        // the box edges
  std::string rule;               // production.rule
  std::optional<double> beta, q;  // rough spheres: production.beta, system.inertia_q
  std::optional<double> b;        // viscoelastic spheres: production.viscoelastic_b
};

RunTheoryParameters run_theory_parameters(const md::config::RunConfig& config);

}  // namespace haff::validation
