#pragma once
// Running a tier: every scenario's variants through the simulator, every check evaluated, and
// the suite-wide tolerances assigned (tolerance.hpp).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "validation/check.hpp"
#include "validation/figure.hpp"
#include "validation/scenario.hpp"
#include "validation/simulator.hpp"
#include "validation/tolerance.hpp"

namespace haff::validation {

struct SuiteOptions {
  Tier tier = Tier::quick;
  double suite_false_alarm = default_suite_false_alarm;
  // Scenario or variant names to run (a name selects a scenario and all its variants); empty: all.
  std::vector<std::string> only;
  // Applied to every configuration after the tier's (e.g. "ensemble.threads=2").
  std::vector<std::string> extra_overrides;
  // Directory for H5MD result files: each variant's output.path points there, and with
  // save_results the results are written (haff run's layout, readable by stored_results_simulator).
  std::filesystem::path results_directory = "results";
  bool save_results = false;
  std::function<void(const std::string&)> log;  // progress lines
};

enum class VariantState { ran, skipped, error };
const char* to_string(VariantState s);

struct VariantOutcome {
  std::string scenario;
  std::string variant;
  std::string label;
  std::string title;
  std::string rationale;
  std::vector<std::string> requires_;
  VariantState state = VariantState::skipped;
  std::string note;         // why skipped, or the error
  std::string config_toml;  // the resolved configuration (empty if it did not load)
  std::vector<std::string> notes;
  std::vector<Figure> figures;
  int d = 0;
  std::int64_t N = 0, realisations = 0;
  double r = std::numeric_limits<double>::quiet_NaN();
  double n = std::numeric_limits<double>::quiet_NaN();
  double tau_max = std::numeric_limits<double>::quiet_NaN();
  double estimated_collisions = std::numeric_limits<double>::quiet_NaN();  // R N (tau_eq + tau_max)/2
  double wall_s = 0.0;
  std::vector<std::size_t> checks;  // indices into SuiteResult::checks
};

// One observable measured by two solvers on the same physical system (Scenario::compare), next
// to theory: a of the compared scenario (e.g. EDMD), b of the scenario that asks (e.g. DSMC).
struct SolverComparison {
  std::string check_id;              // e.g. "a2"
  std::string observable;            // e.g. "a2 = d/(d+2) <c^4>/<c^2>^2 - 1"
  std::string label;                 // sweep label, e.g. "r=0.80"
  std::string solver_a, solver_b;    // "EDMD", "DSMC"
  std::string variant_a, variant_b;  // "heated_steady_state[r=0.80]", "dsmc_heated[r=0.80]"
  std::int64_t N_a = 0, N_b = 0;
  double predicted_a = 0, predicted_b = 0;  // theory at each run's N (finite-N terms differ)
  double measured_a = 0, stderr_a = 0, measured_b = 0, stderr_b = 0;
  std::size_t check = 0;  // index into SuiteResult::checks of the difference check
};

struct SuiteResult {
  Tier tier = Tier::quick;
  std::string simulator;
  std::string simulator_description;
  bool synthetic = false;
  ToleranceAssignment tolerances;
  std::vector<VariantOutcome> variants;
  std::vector<Check> checks;
  std::vector<Figure> summary_figures;  // measured against the swept parameter
  std::vector<SolverComparison> comparisons;
  double wall_s = 0.0;

  [[nodiscard]] std::map<Status, std::size_t> counts() const;
  [[nodiscard]] bool failed() const;  // any check failed
};

// The cost of a variant before running it: R N (tau_eq + tau_max)/2 collisions (NaN without tau_max).
double estimated_collisions(const md::config::RunConfig& c);

// Runs the scenarios of options.tier. Scenario files are checked first (ScenarioError on a bad
// check spec); simulation and check failures are recorded as failed checks, never thrown.
SuiteResult run_suite(const std::vector<Scenario>& scenarios, const Simulator& simulator, const SuiteOptions& options);

// A file-name-safe form of a variant name.
std::string safe_name(const std::string& name);

}  // namespace haff::validation
