#pragma once
// Shared pieces of `haff theory <subcommand>`: the gas/thermostat options every subcommand takes,
// number lists ("0:1000:100", "0,10,50"), the Sonine choice and JSON/table output helpers.

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "theory/heating.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"

namespace haff::app::theory_cli {

// Options common to the subcommands; defaults are the seed paper's (d = 3, n = 0.02, A = 0.001,
// N = 500000, sigma = m = 1, uniform kick of variance 1/12, T0 = 1).
struct CommonOptions {
  int d = 3;
  double n = 0.02;
  double sigma = 1.0;
  double mass = 1.0;
  double A = 0.001;
  long long N = 500000;
  double noise_variance = theory::uniform_kick_variance;
  std::string sonine = "linear";
  bool json = false;

  haff::theory::Gas gas() const;
  haff::theory::WhiteNoiseHeating heating() const;
  haff::theory::SonineApproximation approximation() const;
  nlohmann::json inputs() const;
};

// Adds --d --n --sigma --mass --sonine --json, and with heating also --A --N --noise-variance.
void add_common_options(CLI::App& cmd, CommonOptions& o, bool heating);

// "start:stop:step" (stop included when it lands on the grid, to 1e-9 of a step) and comma
// lists of numbers or ranges. Throws std::invalid_argument naming the option on bad input.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// Prints a JSON object or, for humans, the given table text.
void emit(bool json, const nlohmann::json& object, const std::string& table);

// The subcommands (one file each).
void register_steady(CLI::App& theory);
void register_ode(CLI::App& theory);
void register_haff(CLI::App& theory);
void register_vacf(CLI::App& theory);
void register_a2(CLI::App& theory);
void register_stability(CLI::App& theory);
void register_table(CLI::App& theory);
void register_structure(CLI::App& theory);
void register_viscoelastic(CLI::App& theory);

}  // namespace haff::app::theory_cli
