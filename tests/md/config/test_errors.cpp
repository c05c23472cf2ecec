// Every kind of bad input is an error that names the full key, reported before any work starts.
#include <gtest/gtest.h>

#include "md/config/load.hpp"
#include "tests/md/config/test_helpers.hpp"

namespace haff::md::config {
namespace {

using test::errors_of;
using test::joined;
using test::minimal_toml;

// The configuration fails with exactly one error, which contains `expected`.
void expect_single_error(const std::string& text, const std::vector<std::string>& overrides,
                         const std::string& expected) {
  const auto errors = errors_of(text, overrides);
  ASSERT_EQ(errors.size(), 1u) << joined(errors);
  EXPECT_NE(errors[0].find(expected), std::string::npos) << "got: " << errors[0] << "\nexpected: " << expected;
}
void expect_single_error(const std::vector<std::string>& overrides, const std::string& expected) {
  expect_single_error(minimal_toml, overrides, expected);
}

TEST(ConfigErrors, UnknownKeyIsNamedWithSuggestionAndAllowedKeys) {
  expect_single_error(std::string(minimal_toml) + "[thermostat]\nkindd = \"none\"\n", {},
                      "unknown key \"thermostat.kindd\" (did you mean \"thermostat.kind\"?); [thermostat] allows: "
                      "kind, A, dt, noise, noise_scaling (test.toml:9)");
  expect_single_error(
      {"production.rr=0.5"},
      "unknown key \"production.rr\" (did you mean \"production.r\"?); "
      "[production] allows: rule, r, r_matrix, t_c, beta, viscoelastic_b, tau_max, t_max, collisions_max "
      "(--set)");
  expect_single_error({"sampling.tau.stepp=3"}, "unknown key \"sampling.tau.stepp\"");
}

// Rough-sphere keys are refused under another rule (a run meant to be rough must not quietly run
// smooth spheres), required or range-checked under the rough rule.
TEST(ConfigErrors, RoughSphereKeysApplyOnlyToTheRoughRule) {
  expect_single_error({"production.beta=0.5"},
                      "production.beta does not apply with production.rule = \"constant\": it only has an effect "
                      "when `production.rule` = \"rough\"; remove it");
  expect_single_error({"production.rule=\"tc\"", "production.t_c=0.001", "system.inertia_q=0.5"},
                      "system.inertia_q does not apply with production.rule = \"tc\"");
  expect_single_error({"production.rule=\"rough\""}, "production.beta is required when `production.rule` = \"rough\"");
  expect_single_error({"production.rule=\"rough\"", "production.beta=1.5"}, "production.beta");
  expect_single_error({"production.rule=\"rough\"", "production.beta=0.5", "system.inertia_q=0"}, "system.inertia_q");
  expect_single_error({"sampling.observables=[\"temperature\", \"rotational_temperature\"]"},
                      "sampling.observables: the observable \"rotational_temperature\" needs particle spins "
                      "(production.rule = \"rough\"), not production.rule = \"constant\"");
  expect_single_error({"sampling.observables=[\"temperature\", \"spin_moments\"]"},
                      "the observable \"spin_moments\" needs particle spins");
  expect_single_error({"sampling.two_time=[\"angular_velocity_autocorrelation\"]"},
                      "sampling.two_time: the observable \"angular_velocity_autocorrelation\" needs particle spins");
  // DSMC has rough spheres with the hard-sphere kernel only.
  EXPECT_TRUE(
      errors_of(minimal_toml, {"production.rule=\"rough\"", "production.beta=0.5", "system.solver=\"dsmc\""}).empty());
  expect_single_error(
      {"production.rule=\"rough\"", "production.beta=0.5", "system.solver=\"dsmc\"", "dsmc.kernel=\"maxwell\""},
      "production.rule = \"rough\" is not available with dsmc.kernel = \"maxwell\"");
  EXPECT_TRUE(errors_of(minimal_toml, {"production.rule=\"rough\"", "production.beta=0.5", "system.inertia_q=0.5",
                                       "sampling.observables=[\"temperature\", \"rotational_temperature\"]"})
                  .empty());
  EXPECT_TRUE(errors_of(minimal_toml, {"production.rule=\"rough\"", "production.beta=0.5",
                                       "sampling.observables=[\"temperature\", \"spin_moments\"]",
                                       "sampling.two_time=[\"velocity_autocorrelation\", "
                                       "\"angular_velocity_autocorrelation\"]"})
                  .empty());
}

TEST(ConfigErrors, UnknownSectionIsNamed) {
  expect_single_error(
      std::string(minimal_toml) + "[thermostats]\nkind = \"none\"\n", {},
      "unknown section \"thermostats\" (did you mean \"thermostat\"?); the sections are: system, "
      "initial, equilibration, production, thermostat, dsmc, engine, sampling, ensemble, output, checkpoint");
  expect_single_error({"verbose=true"}, "unknown section \"verbose\"");
}

TEST(ConfigErrors, VelocityFieldObservablesNeedPositions) {
  expect_single_error({"system.solver=\"dsmc\"", "sampling.observables=[\"temperature\", \"structure_factor\"]"},
                      "sampling.observables: the observable \"structure_factor\" needs particle positions");
  expect_single_error({"system.solver=\"dsmc\"", "sampling.two_time=[\"transverse_correlation\"]"},
                      "sampling.two_time: the observable \"transverse_correlation\" needs particle positions");
  EXPECT_TRUE(errors_of(minimal_toml, {"system.solver=\"dsmc\"", "dsmc.track_positions=true",
                                       "sampling.observables=[\"velocity_correlation\"]"})
                  .empty());
}

TEST(ConfigErrors, WrongTypeNamesKeyExpectedAndActualType) {
  expect_single_error({"production.r=\"0.9\""},
                      "production.r = \"0.9\" has the wrong type: expected a float, got a string (--set)");
  expect_single_error({"system.N=100.5"}, "system.N = 100.5 has the wrong type: expected an integer, got a float");
  expect_single_error({"output.per_realisation=1"},
                      "output.per_realisation = 1 has the wrong type: expected a boolean (true or false), got an "
                      "integer");
  expect_single_error({"sampling.tau_w=5.0"},
                      "sampling.tau_w = 5.0 has the wrong type: expected an array of floats, got a float");
  expect_single_error({"sampling.tau_w=[0.0, \"x\"]"},
                      "sampling.tau_w[1] = \"x\" has the wrong type: expected a float, got a string");
  expect_single_error({"sampling.tau=5"},
                      "sampling.tau = 5 must be a table ([sampling.tau] with keys spacing, start, "
                      "stop, points, values, include_zero), not an integer");
  expect_single_error({"production.r=abc"}, "production.r = abc is not a valid value: expected a float (--set)");
}

TEST(ConfigErrors, OutOfRangeNamesKeyValueAndInterval) {
  expect_single_error({"production.r=1.3"}, "production.r = 1.3 is outside (0, 1]");
  expect_single_error({"production.r=0"}, "production.r = 0 is outside (0, 1]");
  expect_single_error({"system.d=4"}, "system.d = 4 is outside [2, 3]");
  expect_single_error({"system.N=1"}, "system.N = 1 is outside [2, ∞)");
  expect_single_error({"initial.T0=-1.0"}, "initial.T0 = -1.0 is outside (0, ∞)");
  expect_single_error({"sampling.tau_w=[0, -1]"}, "sampling.tau_w[1] = -1 is outside [0, ∞)");
  expect_single_error({"production.r=nan"}, "production.r = nan is not a finite number");
  expect_single_error({"sampling.histogram.bins=0", "sampling.histogram.tau=[1.0]"},
                      "sampling.histogram.bins = 0 is outside [1, ∞)");
}

TEST(ConfigErrors, ChoiceOutsideTheListNamesTheChoices) {
  expect_single_error({"thermostat.kind=whitenoise"},
                      "thermostat.kind = \"whitenoise\" is not allowed (did you mean \"white_noise\"?); choose one "
                      "of: \"none\", \"white_noise\", \"white_noise_poisson\"");
  expect_single_error({"sampling.observables=[\"temperature\", \"temprature\"]"},
                      "sampling.observables[1] = \"temprature\" is not allowed (did you mean \"temperature\"?)");
  expect_single_error({"sampling.observables=[\"temperature\", \"temperature\"]"},
                      "sampling.observables[1] = \"temperature\" appears twice in sampling.observables");
}

TEST(ConfigErrors, ListsMustIncrease) {
  expect_single_error({"sampling.tau_w=[0.0, 10.0, 5.0]"},
                      "sampling.tau_w[2] = 5.0 does not exceed sampling.tau_w[1] = 10.0: the list must be strictly "
                      "increasing");
  expect_single_error({"output.snapshots=[1.0, 1.0]"}, "output.snapshots[1] = 1.0 does not exceed");
}

TEST(ConfigErrors, ConflictingAndInconsistentKeys) {
  expect_single_error({"system.n=0.02", "system.box=[20, 20, 20]"}, "system.n and system.box are both given");
  expect_single_error({"system.box=[20, 20]"}, "system.box has 2 edges but system.d = 3");
  expect_single_error({"system.box=[20, 1.5, 20]"}, "system.box[1] = 1.5 must exceed 2 system.sigma = 2.0");
  expect_single_error({"system.N=2", "system.n=0.5"}, "the box edge (N/n)^(1/d) = 1.5874");
  expect_single_error({"system.n=1.5"}, "above close packing 0.7404804896930611 in d = 3");
  expect_single_error({"system.n=0.8"},
                      "the most random sequential placement reaches in reasonable time in d = 3: set "
                      "initial.placement = \"lattice\"");
  // Just beyond the limit: the check refuses it (the placement would), and the message shows the
  // digits that put it beyond.
  expect_single_error({"system.n=0.5729577951308232"},
                      "system.n = 0.5729577951308232 and system.sigma give packing fraction 0.300000000000000");
  expect_single_error({"checkpoint.path=haff.h5"}, "checkpoint.path = \"haff.h5\" is the same file as output.path");
}

TEST(ConfigErrors, MissingRequiredKeys) {
  expect_single_error("[production]\nr = 0.9\ntau_max = 1.0\n", {}, "system.N is required (integer in [2, ∞))");
  expect_single_error("[system]\nN = 100\n[production]\nr = 0.9\n", {},
                      "production needs an end: give at least one of production.tau_max, production.t_max and "
                      "production.collisions_max");
  expect_single_error({"production.rule=tc"}, "production.t_c is required when `production.rule` = \"tc\"");
  // Without a steady state (r = 1) there is no default kick interval.
  expect_single_error({"thermostat.kind=white_noise", "production.r=1"},
                      "thermostat.dt is required when `thermostat.kind` is not \"none\"");
}

TEST(ConfigErrors, GridsMustBeConsistentAndInsideTheRun) {
  expect_single_error({"sampling.tau.start=0"},
                      "sampling.tau.start = 0.0 must be > 0 for a log grid (sampling.tau.include_zero adds a point at "
                      "0)");
  expect_single_error({"sampling.tau.stop=0.05"},
                      "sampling.tau.stop = 0.05 must be greater than sampling.tau.start = 0.1");
  expect_single_error(
      {"sampling.tau.stop=20"},
      "sampling.tau.stop = 20.0 lies beyond production.tau_max = 10.0: the production phase ends there");
  expect_single_error({"sampling.tau.spacing=list"},
                      "sampling.tau.values is empty but sampling.tau.spacing = \"list\"");
  expect_single_error({"sampling.t.spacing=linear"},
                      "sampling.t.stop is required: it defaults to production.t_max, which is not set");
  expect_single_error({"sampling.tau_w=[20.0]"}, "sampling.tau_w[0] = 20.0 lies beyond production.tau_max = 10.0");
  expect_single_error({"sampling.tau_w=[4.0]", "sampling.lag.stop=8"},
                      "sampling.lag.stop = 8.0 (after the first waiting time sampling.tau_w[0] = 4.0) lies beyond "
                      "production.tau_max = 10.0");
  expect_single_error({"sampling.histogram.tau=[0.0, 11.0]"},
                      "sampling.histogram.tau[1] = 11.0 lies beyond production.tau_max = 10.0");
  expect_single_error({R"(sampling.observables=["structure_factor"])", "sampling.structure.tau=[0.0, 12.0]"},
                      "sampling.structure.tau[1] = 12.0 lies beyond production.tau_max = 10.0");
}

TEST(ConfigErrors, SyntaxErrorNamesLine) {
  const auto errors = errors_of("[system]\nN = 100\n[production\nr = 0.9\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("test.toml:3:"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("TOML syntax error"), std::string::npos) << errors[0];
}

TEST(ConfigErrors, MalformedOverrides) {
  expect_single_error({"production.r"}, "--set \"production.r\": expected key=value");
  expect_single_error({"production..r=1"}, "is not a dotted key");
  expect_single_error({"production.r.x=1"},
                      "--set production.r.x: production.r is a float in the configuration, "
                      "not a table");
}

TEST(ConfigErrors, AllErrorsAreReportedAtOnce) {
  const auto errors = errors_of(R"(
[system]
N = 1
d = 5
[production]
r = 2.0
tau_max = 10.0
[thermostat]
kind = "hot"
[outptu]
path = "x"
)");
  ASSERT_EQ(errors.size(), 5u) << joined(errors);
  const std::string all = joined(errors);
  for (const char* key : {"system.N = 1", "system.d = 5", "production.r = 2.0", "thermostat.kind = \"hot\"",
                          "unknown section \"outptu\""})
    EXPECT_NE(all.find(key), std::string::npos) << key;
  // In the order of the file's lines, not of the keys.
  EXPECT_NE(errors[0].find("system.N = 1"), std::string::npos) << all;
  EXPECT_NE(errors[2].find("production.r = 2.0"), std::string::npos) << all;
  EXPECT_NE(errors[4].find("unknown section \"outptu\""), std::string::npos) << all;
  // what() carries every error too, for callers that only print the exception.
  try {
    test::load("[system]\nN = 1\nd = 5\n[production]\nr = 0.5\ntau_max = 1.0\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("2 configuration errors:\n  system.N = 1"), std::string::npos) << e.what();
  }
}

TEST(ConfigErrors, UnreadableFileIsNamed) {
  try {
    load_file("/nonexistent/haff.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/haff.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace haff::md::config
