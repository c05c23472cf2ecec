#pragma once
// The one place where the harness meets a simulation: a Simulator turns a resolved run
// configuration into ensemble results (per-realisation records of every series the
// configuration asks for, md/io/results.hpp) and says which capabilities it has. A scenario
// that requires a capability the simulator lacks is skipped with "skipped: not in this build".

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/results.hpp"

namespace haff::md::run {
struct EnsembleProgress;
}

namespace haff::validation {

using Simulate = std::function<md::io::EnsembleResults(const md::config::RunConfig&)>;

// Capability names used in scenarios' `requires`.
namespace capability {
inline constexpr const char* edmd = "solver.edmd";  // the event-driven engine and its ensemble runner
inline constexpr const char* dsmc = "solver.dsmc";  // the DSMC solver (md/dsmc/)
// "thermostat.<name>" of a thermostat of md/thermostats/thermostat_list.hpp, by its `name`.
std::string thermostat(std::string_view name);
// thermostat(name) of every thermostat of the list that acts (all but free cooling's, which
// every simulator has).
std::set<std::string> thermostats();
// Both solvers and thermostats(): what this build's solvers, and results they stored, have.
std::set<std::string> all();
}  // namespace capability

struct Simulator {
  std::string name;  // shown in the report, e.g. "haff", "synthetic", "stored results"
  std::set<std::string> capabilities;
  Simulate simulate;       // empty: nothing can run
  bool synthetic = false;  // data drawn around the theory: a self-test of the harness only
  std::string description;
  // Optional finer probe: a reason why this configuration cannot run in this build, or nullopt.
  std::function<std::optional<std::string>(const md::config::RunConfig&)> unavailable;

  // Capabilities of `required` this simulator lacks.
  [[nodiscard]] std::vector<std::string> missing(const std::vector<std::string>& required) const;
};

// This build's solvers: md::run::run_ensemble runs EDMD or DSMC as the configuration's
// system.solver says, with the thermostats both share. `progress`, if given, receives the run
// driver's reports (every two seconds) of each ensemble as it runs.
using EnsembleProgressReport = std::function<void(const md::run::EnsembleProgress&)>;
Simulator solver_simulator(EnsembleProgressReport progress = {});

// Results read back from H5MD files written earlier (haff run, or `haff validate --save-results`):
// the configuration's output.path, resolved against `directory`. The file's stored configuration
// must equal the requested one apart from output.*, checkpoint.* and ensemble.threads.
Simulator stored_results_simulator(const std::string& directory, std::set<std::string> capabilities);

}  // namespace haff::validation
