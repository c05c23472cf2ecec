// Every scenario file of validation/scenarios is valid: its [validation] table, its check specs,
// and the run configuration of every tier and variant (EDMD and DSMC). And the quick tier stays cheap.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "md/config/config.hpp"
#include "validation/checks/check_kind.hpp"
#include "validation/scenario.hpp"
#include "validation/simulator.hpp"
#include "validation/suite.hpp"
#include "validation/synthetic.hpp"

namespace haff::validation {
namespace {

const std::filesystem::path scenario_dir = std::filesystem::path(HAFF_SOURCE_DIR) / "validation" / "scenarios";

bool runs_dsmc(const Scenario& s) {
  for (const auto& r : s.requires_)
    if (r == capability::dsmc) return true;
  return false;
}

TEST(Scenarios, EveryFileLoadsAndItsChecksAreKnown) {
  const auto scenarios = load_scenarios(scenario_dir);
  ASSERT_GE(scenarios.size(), 9u);
  const std::set<std::string> known = capability::all();
  for (const auto& s : scenarios) {
    SCOPED_TRACE(s.name);
    EXPECT_NO_THROW(validate_check_specs(s));
    EXPECT_FALSE(s.rationale.empty());
    EXPECT_FALSE(s.requires_.empty());
    for (const auto& r : s.requires_) EXPECT_TRUE(known.count(r)) << r;
    for (auto tier : {Tier::quick, Tier::standard, Tier::full}) {
      EXPECT_TRUE(s.in_tier(tier)) << to_string(tier);
      for (const auto& v : s.variants(tier)) {
        SCOPED_TRACE(v.name);
        md::config::Loaded loaded;
        ASSERT_NO_THROW(loaded = s.configuration(v)) << v.name;
        const auto& c = loaded.config;
        // A heated configuration must say it needs its thermostat.
        if (c.thermostat.kind != md::config::ThermostatKind::named("none")) {
          EXPECT_NE(std::find(s.requires_.begin(), s.requires_.end(), capability::thermostat(c.thermostat.kind.name())),
                    s.requires_.end());
        }
        EXPECT_TRUE(c.production.tau_max.has_value());
        EXPECT_EQ(c.system.solver == md::config::Solver::dsmc, runs_dsmc(s)) << "requires solver.dsmc iff DSMC";
      }
    }
  }
}

TEST(Scenarios, DsmcScenariosSayTheyNeedTheSolver) {
  for (const auto& s : load_scenarios(scenario_dir))
    if (s.name.rfind("dsmc", 0) == 0) {
      EXPECT_TRUE(runs_dsmc(s)) << s.name;
    }
}

// The quick tier runs in `make test`: at most 4e7 EDMD collisions in all (at >= 2.5e5
// collisions/s on each of 2 threads, heated runs included, that is under 80 s of simulation) and
// 2e8 DSMC collisions (about 1e7/s per thread with sampling and kicks: under 15 s per thread,
// measured 25 s wall in all).
TEST(Scenarios, QuickTierFitsItsBudget) {
  double edmd = 0, dsmc = 0;
  for (const auto& s : load_scenarios(scenario_dir))
    for (const auto& v : s.variants(Tier::quick))
      (runs_dsmc(s) ? dsmc : edmd) += estimated_collisions(s.configuration(v).config);
  EXPECT_LE(edmd, 4e7);
  EXPECT_GT(edmd, 1e6);
  EXPECT_LE(dsmc, 2e8);
  EXPECT_GT(dsmc, 1e7);
}

const char* minimal = R"(
[system]
N = 100
[production]
r = 0.9
tau_max = 10.0
[validation]
title = "t"
rationale = "r"
requires = ["solver.edmd"]
[validation.tiers.quick]
system.N = 200
[validation.tiers.standard]
system.N = 400
[[validation.checks]]
kind = "haff_rate_tau"
tau_from = 1.0
)";

TEST(Scenarios, TiersOverrideAndTheValidationTableIsStripped) {
  const auto s = parse_scenario(minimal, "minimal.toml");
  EXPECT_TRUE(s.in_tier(Tier::quick));
  EXPECT_FALSE(s.in_tier(Tier::full));
  const auto v = s.variants(Tier::standard);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(s.configuration(v[0]).config.system.N, 400);
  EXPECT_EQ(s.run_toml.find("validation"), std::string::npos);
  // Line numbers are kept: the [production] table is still on line 4, so that configuration
  // errors point into the scenario file.
  std::size_t lines = 0;
  for (char ch : s.run_toml.substr(0, s.run_toml.find("[production]"))) lines += ch == '\n';
  EXPECT_EQ(lines, 3u);
}

TEST(Scenarios, SweepMakesOneVariantPerValueWithTierSubsets) {
  std::string text = minimal;
  text += "[validation.sweep]\nkey = \"production.r\"\nvalues = [0.8, 0.9]\nquick = [0.9]\n";
  const auto s = parse_scenario(text, "sweep.toml");
  const auto quick = s.variants(Tier::quick);
  ASSERT_EQ(quick.size(), 1u);
  EXPECT_EQ(quick[0].name, "sweep[r=0.9]");
  EXPECT_DOUBLE_EQ(s.configuration(quick[0]).config.production.r, 0.9);
  EXPECT_EQ(s.variants(Tier::standard).size(), 2u);
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    const auto s = parse_scenario(text, "bad.toml");
    validate_check_specs(s);
    ADD_FAILURE() << "no error for " << fragment;
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Scenarios, BadFilesNameTheProblem) {
  expect_error(std::string(minimal) + "[validation.extra]\nx = 1\n", "unknown key validation.extra");
  expect_error(std::string(minimal) + "[validation.tiers.huge]\nsystem.N = 1\n", "unknown tier");
  expect_error(std::string(minimal) + "[[validation.checks]]\nkind = \"no_such_kind\"\nid = \"z\"\n",
               "unknown check kind");
  expect_error(std::string(minimal) + "[[validation.checks]]\nkind = \"a2\"\ntau_fro = 3.0\n",
               "unknown parameter tau_fro");
  expect_error(std::string(minimal) + "[[validation.checks]]\nkind = \"a2\"\nmodel_relative = 0.1\n", "model_source");
  expect_error(std::string(minimal) + "[[validation.checks]]\nkind = \"a2\"\ndeviation = true\n", "deviation_reason");
  expect_error(std::string(minimal) + "[[validation.checks]]\nkind = \"haff_rate_tau\"\n", "two checks are called");
  expect_error(std::string(minimal) + "[validation.sweep]\nkey = \"system.N\"\nvalues = [1, 2]\n",
               "overrides the swept key");
}

TEST(Scenarios, OverrideValuesAreTomlText) {
  const auto t = toml::parse("a = \"x y\"\nb = 0.1\nc = [1.0, 2.5]\nd = 3\ne = true\nf = 1e-30");
  EXPECT_EQ(toml_value_text(*t.get("a")), "\"x y\"");
  EXPECT_EQ(toml_value_text(*t.get("b")), "0.1");
  EXPECT_EQ(toml_value_text(*t.get("c")), "[1.0, 2.5]");
  EXPECT_EQ(toml_value_text(*t.get("d")), "3");
  EXPECT_EQ(toml_value_text(*t.get("e")), "true");
  EXPECT_EQ(toml::parse("v = " + toml_value_text(*t.get("f")))["v"].value<double>(), 1e-30);
}

// Every kind documents what it measures and lists its own parameters once, none of them common.
TEST(CheckKinds, EveryKindIsDeclaredOnceWithItsDocumentation) {
  std::set<std::string> kinds;
  for (const auto& k : check_kinds()) {
    SCOPED_TRACE(k.kind);
    EXPECT_TRUE(kinds.insert(k.kind).second) << "declared twice";
    EXPECT_FALSE(k.observable.empty());
    EXPECT_FALSE(k.estimator.empty());
    EXPECT_TRUE(k.run);
    const std::set<std::string> own(k.parameters.begin(), k.parameters.end());
    EXPECT_EQ(own.size(), k.parameters.size()) << "a parameter listed twice";
    for (const auto& p : common_parameters()) EXPECT_FALSE(own.count(p)) << p;
  }
}

// docs/validation.md carries the table generated from the kinds' declarations.
TEST(CheckKinds, DocsValidationCarriesTheCurrentReference) {
  std::ifstream in(std::string(HAFF_SOURCE_DIR) + "/docs/validation.md");
  ASSERT_TRUE(in) << "docs/validation.md is missing";
  std::stringstream buffer;
  buffer << in.rdbuf();
  EXPECT_NE(buffer.str().find(check_reference_markdown()), std::string::npos)
      << "docs/validation.md is out of date; paste the output of `build/bin/haff validate --check-reference` in "
         "place of its table of check kinds";
}

// The synthetic biases by name, as the command line and the Python module take them.
TEST(SyntheticBiases, AreFoundByTheirNames) {
  SyntheticOptions o;
  for (const auto& b : synthetic_biases) {
    double* member = synthetic_bias(o, b.name);
    ASSERT_NE(member, nullptr) << b.name;
    EXPECT_EQ(member, &(o.*b.member));
    EXPECT_NE(synthetic_bias_names().find(b.name), std::string::npos);
  }
  EXPECT_EQ(synthetic_bias(o, "entropy"), nullptr);
  *synthetic_bias(o, "vacf_rate") = 0.3;
  EXPECT_EQ(o.vacf_rate_bias, 0.3);
}

}  // namespace
}  // namespace haff::validation
