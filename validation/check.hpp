#pragma once
// One theory-versus-simulation comparison and its verdict.
//
// A check states what was measured (observable, estimator), what theory predicts (prediction,
// computed from theory/ at run time), the standard error of the estimator and the distribution
// of (measured - predicted)/stderr if the theory were exact (normal, Student t with `dof` degrees
// of freedom, or chi-squared for a goodness-of-fit statistic), and the known approximation error
// of the theory as a list of model terms, each with its source. It passes when
//
//     |measured - predicted| <= k * stderr + sum of model terms,
//
// where k is not chosen per check but by the suite (tolerance.hpp): every check of a run gets
// the same false-alarm probability alpha_suite / M, so that the whole suite of M checks raises a
// false alarm with probability at most alpha_suite (Bonferroni). Nothing else enters the verdict.
//
// Where the theory is known not to hold (clustering above the critical length, long-time tails,
// the non-exponential decay of C), the check is a measured deviation: it is reported with its
// uncertainty and never passes or fails. A check of a scenario the build cannot run is skipped.

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haff::validation {

enum class Status { pass, fail, deviation, skipped };

// The null distribution of z = (measured - predicted)/stderr when the prediction is exact.
enum class Distribution {
  normal,       // many independent contributions (e.g. a chi-squared statistic's normal limit)
  student_t,    // a mean over `dof + 1` independent realisations with an estimated variance
  chi_squared,  // measured = chi^2/dof of a goodness-of-fit test, predicted 1, stderr sqrt(2/dof)
};

// One part of the model tolerance: an absolute error bound on the prediction and where it comes
// from (e.g. "next Sonine order: size of the first Sonine correction", "Carnahan-Starling chi").
struct ModelTerm {
  double value = 0.0;  // >= 0, in the units of the prediction
  std::string source;
};

struct Check {
  std::string name;        // unique within a report, e.g. "free_cooling_3d/haff_rate_tau"
  std::string scenario;    // scenario (and variant) it belongs to
  std::string observable;  // what was measured, e.g. "d ln T / d tau"
  std::string estimator;   // how, e.g. "WLS slope of ln T per realisation, mean +- stderr over 16"
  std::string prediction;  // what theory says and where it comes from

  double measured = std::numeric_limits<double>::quiet_NaN();
  double stderr_ = 0.0;  // standard error of `measured` (>= 0; 0 for an exact measurement)
  double predicted = std::numeric_limits<double>::quiet_NaN();
  Distribution distribution = Distribution::normal;
  double dof = std::numeric_limits<double>::infinity();  // of the t or chi-squared distribution

  std::vector<ModelTerm> model;  // known approximation error of the prediction
  bool expect_agreement = true;  // false: theory known not to hold; reported as a deviation
  bool skipped = false;
  std::string note;  // why skipped, why failed (e.g. a missing series), or what a deviation shows

  // Statistical tolerance in standard errors; set by assign_tolerances() (tolerance.hpp). NaN
  // until then, and a check with NaN k cannot pass.
  double k_sigma = std::numeric_limits<double>::quiet_NaN();
  // The per-check false-alarm probability behind k_sigma (alpha_suite / M).
  double false_alarm = std::numeric_limits<double>::quiet_NaN();

  [[nodiscard]] double model_tolerance() const;  // sum of the model terms
  [[nodiscard]] double tolerance() const;        // k * stderr + model_tolerance (NaN if stderr is unknown)
  // (measured - predicted)/stderr; +-inf when stderr is 0 and they differ, 0 when equal; NaN when
  // either is unknown.
  [[nodiscard]] double z() const;
  [[nodiscard]] Status status() const;
};

const char* to_string(Status s);
const char* to_string(Distribution d);
// The summary keys (name, observable, measured, stderr, predicted, tolerance, z, status) and the
// details (scenario, estimator, prediction, distribution, dof, k, false_alarm, model terms, note).
// Non-finite numbers are written as null.
nlohmann::json to_json(const Check& c);
// The eight summary keys only (name, observable, measured, stderr, predicted, tolerance, z,
// status), for the `checks` list of summary.json, and the rest (name plus the details) for its
// parallel `details` list.
nlohmann::json summary_entry(const Check& c);
nlohmann::json details_entry(const Check& c);

// A check that the build could not evaluate because its scenario was skipped.
Check skipped_check(std::string name, std::string scenario, std::string observable, std::string reason);

}  // namespace haff::validation
