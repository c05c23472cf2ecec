#pragma once
// What `haff bench engine` and `haff bench dsmc` share: a benchmark is a run configuration, checked
// like any other (a bad value is an error naming its key), and its simulation is built and
// switched to production by the run driver (md/run/solvers.hpp), as `haff run` builds realisation
// 0 and as the contract tests do; only the timing is the benchmark's own.

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "md/config/load.hpp"
#include "md/config/schema.hpp"
#include "md/run/engine_types.hpp"

namespace haff::app {

// `--set` overrides for the values of the benchmark's parameter options ({key, value} pairs) that
// the rule of `rule` reads (production.beta only with rough spheres, say): the rule's parameters
// are the configuration's, declared by the rule (md/common/parameter_key.hpp).
inline std::vector<std::string> rule_overrides(const std::string& rule,
                                               const std::vector<std::pair<std::string, double>>& values) {
  md::config::RunConfig probe;
  probe.production.rule = md::config::parse_name<md::config::CollisionRule>(rule, "--rule");
  std::vector<std::string> out;
  for (const auto& [key, value] : values) {
    const auto* spec = md::config::find_key(key);
    if (!spec->used_when || spec->used_when->holds(probe)) out.push_back(fmt::format("{}={}", key, value));
  }
  return out;
}

// The benchmark's configuration: `toml`, then `overrides` (the parameter options, then --set).
inline md::config::RunConfig bench_configuration(const std::string& toml, const std::vector<std::string>& overrides) {
  return md::config::load_string(toml, "benchmark", overrides).config;
}

// The elastic equilibration (to equilibration.tau, by `run_to_tau(sim, tau)`) and the switch to
// production: the clock reset to 0, the production rule and the thermostat started, as the run
// driver does (md/run/realisation.cpp).
template <class Sim, class RunToTau>
void equilibrate_and_start_production(Sim& sim, const md::config::RunConfig& c, RunToTau&& run_to_tau) {
  if (c.equilibration.tau > 0.0) run_to_tau(sim, c.equilibration.tau);
  sim.reset_clock();
  md::run::SolverOps<Sim>::start_production(sim, c);
  sim.start_thermostat();
}

}  // namespace haff::app
