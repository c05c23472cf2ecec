#include "validation/run_theory.hpp"

#include "validation/theory_inputs.hpp"

namespace haff::validation {

RunTheoryParameters run_theory_parameters(const md::config::RunConfig& config) {
  // The same reading of the configuration as the validation checks' (theory_inputs).
  const TheoryInputs in = theory_inputs(config);
  RunTheoryParameters p;
  p.gas.d = in.gas.d;
  p.gas.n = in.gas.n;
  p.gas.sigma = in.gas.sigma;
  p.gas.mass = in.gas.mass;
  p.gas.N = in.N;
  p.gas.A = in.heating.amplitude;
  if (in.heated()) p.gas.noise_variance = in.heating.noise_variance;
  p.r = in.r;
  p.T0 = in.T0;
  p.box = in.box;
  p.rule = config.production.rule.name();
  p.beta = config.production.beta;
  p.q = config.system.inertia_q;
  p.b = config.production.viscoelastic_b;
  return p;
}

}  // namespace haff::validation
