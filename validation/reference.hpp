#pragma once
// Statistical regression references: the measured values and standard errors of a fixed-seed
// tier, stored in data/reference/<tier>.json with the command and commit that produced them. A
// later build is compared with them check by check: the difference of the two measurements
// against k times their combined error sqrt(se_now^2 + se_ref^2), t-distributed with the
// Welch-Satterthwaite degrees of freedom, k from the same Bonferroni rule as the suite
// (tolerance.hpp) over the compared entries. Fixed seeds make an unchanged build reproduce the
// reference exactly; a changed engine gives new, statistically equivalent trajectories, which
// must agree within that error.
//
// References are written only on request (`haff validate --write-reference FILE`), never by a
// test, and never from synthetic data unless explicitly allowed (tests of the mechanism).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "validation/check.hpp"
#include "validation/suite.hpp"

namespace haff::validation {

struct ReferenceEntry {
  std::string name;
  std::string observable;
  double measured = 0.0;
  double stderr_ = 0.0;
  double dof = 0.0;
  bool skipped = false;  // for current measurements: the check did not run
};

struct Reference {
  std::string tier;
  std::string command;
  std::string git_commit;
  std::string haff_version;
  std::string created;  // UTC
  std::string simulator;
  bool synthetic = false;
  std::vector<ReferenceEntry> entries;
};

// Every evaluated check with a finite measurement and standard error (deviations included: they
// are measurements too). Throws std::invalid_argument for synthetic results unless allowed.
Reference make_reference(const SuiteResult& suite, const std::string& command, bool allow_synthetic = false);
// The entries of a run: from a suite, or from its summary.json.
std::vector<ReferenceEntry> measurements_of(const SuiteResult& suite);
std::vector<ReferenceEntry> measurements_of(const nlohmann::json& summary);

nlohmann::json to_json(const Reference& r);
Reference reference_from_json(const nlohmann::json& j);
void write_reference(const Reference& r, const std::filesystem::path& file);
Reference read_reference(const std::filesystem::path& file);

// One check per reference entry, named "regression/<name>": pass when the current value agrees
// with the reference within the combined error; fail when it drifts or is missing; skipped when
// the current run skipped it. Tolerances assigned over these checks with suite_false_alarm.
std::vector<Check> compare_with_reference(const std::vector<ReferenceEntry>& current, const Reference& reference,
                                          double suite_false_alarm);

}  // namespace haff::validation
