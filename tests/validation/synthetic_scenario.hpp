#pragma once
// Running one check kind of a small scenario on synthetic results, for the calibration tests.

#include <string>

#include "validation/checks/check_kind.hpp"
#include "validation/scenario.hpp"
#include "validation/synthetic.hpp"
#include "validation/tolerance.hpp"

namespace haff::validation::test {

struct SyntheticRun {
  Scenario scenario;
  Variant variant;
  md::config::RunConfig config;
};

inline SyntheticRun prepare(const std::string& text, Tier tier = Tier::quick) {
  SyntheticRun s{parse_scenario(text, "synthetic_test.toml"), {}, {}};
  s.variant = s.scenario.variants(tier).at(0);
  s.config = s.scenario.configuration(s.variant).config;
  return s;
}

// All checks of the scenario on one synthetic draw, with tolerances at the given suite rate.
inline std::vector<Check> run_checks(const SyntheticRun& s, const SyntheticOptions& o, double alpha = 0.05) {
  const auto results = synthesise(s.config, o);
  std::vector<Check> out;
  for (const auto& spec : s.scenario.checks) {
    CheckContext ctx{s.scenario, s.variant, s.config, results, spec, true};
    auto produced = run_check(ctx);
    for (auto& c : produced.checks) out.push_back(std::move(c));
  }
  assign_tolerances(out, alpha);
  return out;
}

}  // namespace haff::validation::test
