// The check kinds of heated viscoelastic spheres (viscoelastic_steady_temperature,
// viscoelastic_a2) on the real scenario file, with results made to order: T and a2 at the moment
// equations' fixed point pass, and a systematic error of the size the checks must catch fails. The
// synthetic simulator follows the constant-r theory and cannot serve here; the results below are
// its series (shapes, grids, clocks) with T and a2 replaced, plus per-sample noise of the size of
// an N = 1000 gas.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "theory/heating.hpp"
#include "theory/viscoelastic.hpp"
#include "validation/series.hpp"
#include "validation/suite.hpp"
#include "validation/synthetic.hpp"
#include "validation/theory_inputs.hpp"

namespace haff::validation {
namespace {

const std::filesystem::path scenario_dir = std::filesystem::path(HAFF_SOURCE_DIR) / "validation" / "scenarios";

struct Bias {
  double temperature_relative = 0.0;
  double a2_absolute = 0.0;
};

// The heated steady state of the configuration, with the errors of `bias`; per-sample noise of
// relative size 0.02 on T and 0.03 on a2 (a snapshot of N = 1000 particles), fixed seed.
md::io::EnsembleResults steady_results(const md::config::RunConfig& config, const Bias& bias) {
  SyntheticOptions exact;
  exact.noise = 0.0;
  md::io::EnsembleResults results = synthesise(config, exact);
  const TheoryInputs in = theory_inputs(config);
  theory::ViscoelasticModel model;
  model.gas = in.gas;
  model.b = *config.production.viscoelastic_b;
  model.heating = theory::heating_rate(in.heating, in.gas.mass);
  const auto steady = theory::viscoelastic_steady_state(model);
  std::mt19937_64 gen(20261220);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (auto& s : results.observables) {
    const bool temperature = s.name == series::temperature;
    const bool moments = s.name == series::velocity_moments;
    if (!temperature && !moments) continue;
    md::stats::EnsembleTable values(s.values.shape());
    for (std::int64_t r : s.values.realisations()) {
      const auto old = s.values.record(r);
      std::vector<double> record(old.begin(), old.end());
      if (temperature) {
        for (double& T : record) T = steady.T * (1.0 + bias.temperature_relative) * (1.0 + 0.02 * noise(gen));
      } else {
        for (std::size_t i = series::moment_a2; i < record.size(); i += 3)
          record[i] = steady.a2 + bias.a2_absolute + 0.03 * noise(gen);
      }
      values.insert(r, std::move(record));
    }
    s.values = std::move(values);
  }
  return results;
}

Simulator made_to_order(const Bias& bias) {
  Simulator s;
  s.name = "made to order";
  s.capabilities = {capability::edmd, capability::thermostat("white_noise")};
  s.simulate = [bias](const md::config::RunConfig& config) { return steady_results(config, bias); };
  return s;
}

Status status_of(const SuiteResult& suite, const std::string& kind) {
  for (const auto& c : suite.checks)
    if (c.name.find(kind) != std::string::npos) return c.status();
  ADD_FAILURE() << "no check " << kind;
  return Status::skipped;
}

SuiteResult run(const Bias& bias) {
  SuiteOptions o;
  o.tier = Tier::quick;
  o.only = {"viscoelastic_heated_3d"};
  return run_suite(load_scenarios(scenario_dir), made_to_order(bias), o);
}

TEST(ViscoelasticChecks, TheSteadyStateOfTheMomentEquationsPasses) {
  const auto suite = run({});
  EXPECT_EQ(status_of(suite, "viscoelastic_steady_temperature"), Status::pass);
  EXPECT_EQ(status_of(suite, "viscoelastic_a2"), Status::pass);
}

// 5% in T is twice the quick tier's tolerance (1% model error, 3.3 standard errors of 16
// realisations); 0.02 in a2 is more than its whole value, and the tolerance is about 0.009.
TEST(ViscoelasticChecks, AWrongSteadyTemperatureFails) {
  const auto suite = run({0.05, 0.0});
  EXPECT_EQ(status_of(suite, "viscoelastic_steady_temperature"), Status::fail);
  EXPECT_EQ(status_of(suite, "viscoelastic_a2"), Status::pass);
}

TEST(ViscoelasticChecks, AWrongA2Fails) {
  const auto suite = run({0.0, 0.02});
  EXPECT_EQ(status_of(suite, "viscoelastic_steady_temperature"), Status::pass);
  EXPECT_EQ(status_of(suite, "viscoelastic_a2"), Status::fail);
}

}  // namespace
}  // namespace haff::validation
