#pragma once
// Shared pieces of `haff theory <subcommand>`: the gas/thermostat options every subcommand takes,
// the run configuration they can come from (--config FILE), number lists ("0:1000:100",
// "0,10,50"), the Sonine choice and JSON/table output helpers.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "theory/queries/queries.hpp"
#include "validation/run_theory.hpp"

namespace haff::app::theory_cli {

// Options common to the subcommands: the gas and thermostat of theory/queries (the seed paper's
// defaults), whether to print JSON, and the run configuration of --config.
struct CommonOptions : haff::theory::queries::GasInputs {
  bool json = false;
  std::string config;  // --config FILE: a run configuration (docs/config.md)
  // What --config fixes (validation/run_theory.hpp), read once the subcommand's options are parsed;
  // the gas and thermostat options not given on the command line are then set from it.
  std::optional<haff::validation::RunTheoryParameters> run;
  std::map<std::string, CLI::Option*> options;  // the gas options, by name, to see which were given
};

// Adds --d --n --sigma --mass --sonine --json --config, and with heating also --A --N
// --noise-variance. With --config FILE, every gas option not given takes the run's value
// (d, n, sigma, mass, N, A: 0 without a thermostat, the kick variance).
void add_common_options(CLI::App& cmd, CommonOptions& o, bool heating);

// A parameter that the command line gives or --config fixes (r, T0, ...): the option's value
// when it was given, else the run's when there is one, else `fallback`; with neither and no
// fallback, std::invalid_argument saying that `name` (or --config) is required.
double given_or_run(const CLI::Option* option, double value, std::optional<double> from_run,
                    std::optional<double> fallback, const std::string& name);

// "start:stop:step" (stop included when it lands on the grid, to 1e-9 of a step) and comma
// lists of numbers or ranges. Throws std::invalid_argument naming the option on bad input.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// Prints a JSON object or, for humans, the given table text.
void emit(bool json, const nlohmann::json& object, const std::string& table);

// The run's r and T0 (none without --config).
inline std::optional<double> run_r(const CommonOptions& o) {
  return o.run ? std::optional<double>(o.run->r) : std::nullopt;
}
inline std::optional<double> run_T0(const CommonOptions& o) {
  return o.run ? std::optional<double>(o.run->T0) : std::nullopt;
}
// The run's longest box edge (its smallest wave number 2 pi / L); none without --config.
std::optional<double> run_box_edge(const CommonOptions& o);

// The subcommands (one file each).
void register_steady(CLI::App& theory);
void register_ode(CLI::App& theory);
void register_haff(CLI::App& theory);
void register_vacf(CLI::App& theory);
void register_a2(CLI::App& theory);
void register_stability(CLI::App& theory);
void register_table(CLI::App& theory);
void register_structure(CLI::App& theory);
void register_rough(CLI::App& theory);
void register_viscoelastic(CLI::App& theory);
void register_mixture(CLI::App& theory);
void register_shear(CLI::App& theory);

}  // namespace haff::app::theory_cli
