// [validation.compare]: the scenario key parses (and bad keys are named), and compare_solvers
// pairs variants by sweep label into EDMD - DSMC deviation checks with combined errors.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/scenario.hpp"
#include "validation/solver_comparison.hpp"
#include "validation/suite.hpp"

namespace haff::validation {
namespace {

const char* dsmc_scenario = R"(
[system]
solver = "dsmc"
N = 100
[production]
r = 0.9
tau_max = 10.0
[validation]
title = "t"
rationale = "r"
requires = ["solver.dsmc"]
[validation.compare]
scenario = "edmd_twin"
checks = ["a2"]
[validation.tiers.quick]
system.N = 200
[[validation.checks]]
kind = "haff_rate_tau"
tau_from = 1.0
)";

TEST(SolverComparison, CompareTableParsesAndBadKeysAreNamed) {
  const auto s = parse_scenario(dsmc_scenario, "dsmc_twin.toml");
  ASSERT_TRUE(s.compare.has_value());
  EXPECT_EQ(s.compare->scenario, "edmd_twin");
  ASSERT_EQ(s.compare->checks.size(), 1u);
  EXPECT_EQ(s.compare->checks[0], "a2");
  std::string bad = dsmc_scenario;
  bad.replace(bad.find("checks = [\"a2\"]"), 15, "checks = [\"a2\"]\nwhat = 1");
  try {
    (void)parse_scenario(bad, "bad.toml");
    ADD_FAILURE() << "no error for validation.compare.what";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("validation.compare.what"), std::string::npos) << e.what();
  }
}

Check measured(std::string name, double m, double se, double p) {
  Check c;
  c.name = std::move(name);
  c.observable = "a2";
  c.measured = m;
  c.stderr_ = se;
  c.predicted = p;
  return c;
}

VariantOutcome ran(std::string scenario, std::string label, std::int64_t N, std::size_t check) {
  VariantOutcome v;
  v.scenario = scenario;
  v.label = label;
  v.variant = scenario + "[" + label + "]";
  v.state = VariantState::ran;
  v.N = N;
  v.checks = {check};
  return v;
}

TEST(SolverComparison, DifferencesAreDeviationsWithCombinedErrors) {
  Scenario edmd, dsmc;
  edmd.name = "edmd_twin";
  edmd.requires_ = {"solver.edmd"};
  dsmc.name = "dsmc_twin";
  dsmc.requires_ = {"solver.dsmc"};
  dsmc.compare = Comparison{"edmd_twin", {"a2"}};
  for (auto* s : {&edmd, &dsmc}) s->sweep = Sweep{"production.r", {"0.8", "0.9"}, {"r=0.8", "r=0.9"}, {}};

  SuiteResult r;
  r.checks = {
      measured("edmd_twin[r=0.8]/a2", -0.012, 0.0003, -0.011), measured("dsmc_twin[r=0.8]/a2", -0.010, 0.0004, -0.009),
      measured("edmd_twin[r=0.9]/a2", -0.015, 0.0003, -0.013), measured("dsmc_twin[r=0.9]/a2", -0.012, 0.0004, -0.011)};
  r.variants = {ran("edmd_twin", "r=0.8", 500, 0), ran("dsmc_twin", "r=0.8", 20000, 1),
                ran("edmd_twin", "r=0.9", 500, 2), ran("dsmc_twin", "r=0.9", 20000, 3)};
  compare_solvers({edmd, dsmc}, r);

  ASSERT_EQ(r.comparisons.size(), 2u);
  ASSERT_EQ(r.checks.size(), 6u);
  const Check& d = r.checks[r.comparisons[0].check];
  EXPECT_EQ(d.name, "dsmc_twin[r=0.8]/edmd_minus_dsmc_a2");
  EXPECT_DOUBLE_EQ(d.measured, -0.002);
  EXPECT_DOUBLE_EQ(d.stderr_, 0.0005);
  EXPECT_DOUBLE_EQ(d.predicted, -0.002);  // the difference of the predictions: finite-N terms only
  EXPECT_EQ(d.status(), Status::deviation);
  EXPECT_EQ(r.comparisons[1].label, "r=0.9");
  ASSERT_EQ(r.summary_figures.size(), 1u);
  EXPECT_EQ(r.summary_figures[0].series.size(), 4u);  // two solvers, theory at each N
}

TEST(SolverComparison, UnknownComparedScenarioIsAnError) {
  Scenario dsmc;
  dsmc.name = "dsmc_twin";
  dsmc.compare = Comparison{"nowhere", {"a2"}};
  SuiteResult r;
  EXPECT_THROW(compare_solvers({dsmc}, r), ScenarioError);
}

}  // namespace
}  // namespace haff::validation
