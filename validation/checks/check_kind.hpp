#pragma once
// A kind of check: a named comparison a scenario lists in [[validation.checks]] with its
// parameters. Each kind reads the results of one run, computes the prediction from theory/ and
// emits one or more Checks (and the figures that show them). Each file of validation/checks/
// declares its kinds next to their functions (kinds.hpp); docs/validation.md's table of kinds is
// generated from those declarations.
//
// Parameters every kind accepts (applied by the suite after the kind has run):
//   model_relative = 0.01        a model term of that fraction of |predicted| ...
//   model_absolute = 1e-4        ... and/or an absolute one,
//   model_source = "..."         required with either: where the bound comes from
//   deviation = true             report as a measured deviation (theory known not to hold here)
//   deviation_reason = "..."     required with deviation: why
// Kind-specific computed model terms are asked for by name: model = ["sonine", "closure"].

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "md/config/config.hpp"
#include "md/io/results.hpp"
#include "validation/check.hpp"
#include "validation/figure.hpp"
#include "validation/scenario.hpp"

namespace haff::validation {

// Typed access to a check's parameters; remembers which keys were read so that finish() can
// reject the unknown ones (a misspelt parameter is an error, never silently ignored).
class Params {
 public:
  Params(const toml::table& table, std::string where);
  [[nodiscard]] bool has(std::string_view key) const;
  double number(std::string_view key, std::optional<double> fallback = std::nullopt);
  std::optional<double> optional_number(std::string_view key);
  long long integer(std::string_view key, std::optional<long long> fallback = std::nullopt);
  std::string text(std::string_view key, std::optional<std::string> fallback = std::nullopt);
  bool flag(std::string_view key, std::optional<bool> fallback = std::nullopt);
  std::vector<double> numbers(std::string_view key, std::optional<std::vector<double>> fallback = std::nullopt);
  std::vector<std::string> texts(std::string_view key, std::optional<std::vector<std::string>> fallback = std::nullopt);
  // Throws std::invalid_argument naming every key that no accessor asked for.
  void finish() const;
  [[nodiscard]] const std::string& where() const { return where_; }

 private:
  const toml::node* get(std::string_view key);
  const toml::table& table_;
  std::string where_;
  std::set<std::string> used_;
};

struct CheckContext {
  const Scenario& scenario;
  const Variant& variant;
  const md::config::RunConfig& config;
  const md::io::EnsembleResults& results;
  const CheckSpec& spec;
  // The results were drawn around the theory (validation/synthetic.cpp), not simulated: a check
  // of an observable the synthetic draw does not make is skipped.
  bool synthetic = false;
  // The check's name: "<variant>/<id>" or "<variant>/<id>/<suffix>".
  [[nodiscard]] std::string name(const std::string& suffix = "") const;
};

struct CheckOutput {
  std::vector<Check> checks;
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // shown with the variant in the report
};

using CheckFunction = std::function<void(const CheckContext&, Params&, CheckOutput&)>;

struct CheckKind {
  std::string kind;
  std::string observable;               // short, for the placeholder of a check that was skipped
  std::string estimator;                // for the documentation: what is measured, and how
  std::string prediction;               // for the documentation: what theory/ predicts (empty: none)
  std::vector<std::string> parameters;  // kind-specific parameter names (the common ones are implied)
  std::string parameter_notes;          // for the documentation: what some of them may be
  CheckFunction run;
};

// The parameters every kind accepts.
const std::vector<std::string>& common_parameters();

// Every kind (registry.cpp, from the lists of validation/checks/kinds.hpp).
const std::vector<CheckKind>& check_kinds();
// Throws std::invalid_argument listing the known kinds.
const CheckKind& find_check_kind(std::string_view kind);

// Checks every [[validation.checks]] entry of a scenario: a known kind and only parameters that
// kind (or every kind) accepts. Throws ScenarioError naming the file, the check and the key.
void validate_check_specs(const Scenario& scenario);

// The generated table of docs/validation.md (`haff validate --check-reference`), starting with the
// marker line check_reference_marker().
std::string check_reference_markdown();
const char* check_reference_marker();

// Runs one check spec on results: the kind, then the common parameters (declared model terms,
// deviation). A failure to evaluate (missing series, bad parameter) becomes a failed check whose
// note says why, so that the report shows it and the exit status is non-zero.
CheckOutput run_check(const CheckContext& ctx);

}  // namespace haff::validation
