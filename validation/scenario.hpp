#pragma once
// A validation scenario: one TOML file in validation/scenarios/ that is a run configuration
// (docs/config.md) plus a [validation] table the harness strips before the configuration is
// loaded. The [validation] table holds what only the harness needs:
//
//   [validation]
//   title = "..."                     one line for the report
//   rationale = """..."""             why this scenario, what it tests (shown in the report)
//   requires = ["solver.edmd", ...]   capabilities the simulator must have (simulator.hpp)
//
//   [validation.tiers.quick]          overrides of run-configuration keys for each tier, written
//   system.N = 1000                   as TOML (dotted keys or sub-tables); a scenario runs in
//   ensemble.realisations = 16        the tiers it has a table for
//   [validation.tiers.standard] ...
//   [validation.tiers.full] ...
//
//   [validation.sweep]                optional: one run per value of one key
//   key = "production.r"
//   values = [0.8, 0.85, 0.9, 0.95]
//   labels = ["r=0.80", ...]          optional, default "key=value"
//   quick = [0.8]                     optional per-tier subset of the values
//
//   [[validation.checks]]             the comparisons (checks/registry.hpp lists the kinds)
//   kind = "haff_rate_tau"
//   ...parameters of that kind...
//
// Everything is checked when the file is loaded: unknown keys in [validation], unknown tiers,
// a tier or sweep overriding the same key twice, checks without a kind.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "md/config/config.hpp"
#include "md/config/load.hpp"

namespace haff::validation {

enum class Tier { quick, standard, full };
const char* to_string(Tier t);
Tier parse_tier(const std::string& text);  // throws std::invalid_argument naming the allowed tiers

struct CheckSpec {
  std::string kind;
  std::string id;      // `id` parameter, default the kind; unique within the scenario
  toml::table params;  // every key of the [[validation.checks]] entry except kind and id
  std::size_t index = 0;
};

struct Sweep {
  std::string key;
  std::vector<std::string> values;  // as TOML text, e.g. "0.8"
  std::vector<std::string> labels;
  std::map<Tier, std::vector<std::size_t>> subsets;  // tier -> indices into values
};

// One run of a scenario in a tier: the scenario itself, or one value of its sweep.
struct Variant {
  std::string name;                    // "scenario" or "scenario[label]"
  std::string label;                   // empty without a sweep
  std::vector<std::string> overrides;  // sweep value, then the tier's overrides ("key=value")
};

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The same observables measured by another scenario that runs another solver on the same
// physical system ([validation.compare]): scenario = "heated_steady_state", checks = ["a2", ...].
// Variants are paired by their sweep label; the difference of the two measurements is reported
// next to theory (solver_comparison.hpp).
struct Comparison {
  std::string scenario;
  std::vector<std::string> checks;  // check ids both scenarios have
};

struct Scenario {
  std::string name;  // file stem
  std::filesystem::path file;
  std::string title;
  std::string rationale;
  std::vector<std::string> requires_;
  std::string run_toml;  // the file without its [validation] table
  std::map<Tier, std::vector<std::string>> tier_overrides;
  std::optional<Sweep> sweep;
  std::vector<CheckSpec> checks;
  std::optional<Comparison> compare;

  [[nodiscard]] bool in_tier(Tier t) const { return tier_overrides.count(t) != 0; }
  [[nodiscard]] std::vector<Variant> variants(Tier t) const;
  // The resolved run configuration of a variant, with `extra` overrides applied last (the
  // harness's own: threads, no checkpoints). Throws md::config::ConfigError naming the file.
  [[nodiscard]] md::config::Loaded configuration(const Variant& v, const std::vector<std::string>& extra = {}) const;
};

Scenario parse_scenario(std::string_view text, const std::filesystem::path& file);
Scenario load_scenario(const std::filesystem::path& file);
// Every *.toml of a directory, sorted by name.
std::vector<Scenario> load_scenarios(const std::filesystem::path& directory);

// A TOML node as the value text of a --set override (strings quoted, arrays and inline tables
// in TOML syntax, doubles in their shortest exact form).
std::string toml_value_text(const toml::node& node);

}  // namespace haff::validation
