// The run-time facade: every (dimension, rule, thermostat) builds, runs the paper's protocol, and
// restores from its saved state bit for bit; bad specs are refused with the key named.
#include <gtest/gtest.h>

#include <string>

#include "engine_test_support.hpp"
#include "md/observers/temperature.hpp"
#include "md/simulation.hpp"

namespace haff::md {
namespace {

using testing::expect_identical;

SimulationSpec small_spec(int d, RuleKind rule, ThermostatKind thermo) {
  SimulationSpec s;
  s.dimension = d;
  s.N = 200;
  s.number_density = 0.05;
  s.rule = rule;
  s.r = 0.85;
  s.tc = 1e-4;
  s.thermostat = thermo;
  s.white_noise.A = 0.01;
  s.white_noise.dt = 0.5;
  s.seed = 3;
  return s;
}

TEST(Simulation, EveryCombinationRunsTheProtocolAndRestoresExactly) {
  for (int d : {2, 3})
    for (RuleKind rule : {RuleKind::constant, RuleKind::tc})
      for (ThermostatKind thermo :
           {ThermostatKind::none, ThermostatKind::white_noise, ThermostatKind::white_noise_poisson}) {
        SCOPED_TRACE(std::string("d=") + std::to_string(d) + " " + to_string(rule) + " " + to_string(thermo));
        auto sim = make_simulation(small_spec(d, rule, thermo));
        start_production(*sim, 2.0, 0.85);
        EXPECT_EQ(sim->tau(), 0.0);
        EXPECT_EQ(sim->time(), 0.0);
        sim->run(StopCondition::at_tau(3.0));
        const StateArrays middle = sim->save_state();
        sim->run(StopCondition::at_tau(6.0));
        auto again = restore_simulation(middle);
        EXPECT_EQ(again->dimension(), d);
        EXPECT_EQ(again->rule_kind(), rule);
        EXPECT_EQ(again->thermostat_kind(), thermo);
        again->run(StopCondition::at_tau(6.0));
        expect_identical(sim->save_state(), again->save_state());
        EXPECT_FALSE(again->check_overlaps().overlapping);
      }
}

TEST(Simulation, ObserversOfTheWrongDimensionAreRefused) {
  auto sim = make_simulation(small_spec(3, RuleKind::constant, ThermostatKind::none));
  TemperatureObserver<2> wrong(SampleSchedule::linear(Clock::tau, 0.0, 1.0, 3));
  EXPECT_THROW(sim->add_observer(wrong), std::logic_error);
  TemperatureObserver<3> right(SampleSchedule::linear(Clock::tau, 0.0, 1.0, 3));
  sim->add_observer(right);
  sim->run(StopCondition::at_tau(3.0));
  EXPECT_EQ(right.samples().size(), 4u);
}

TEST(Simulation, BadSpecsNameTheKey) {
  auto expect_key = [](SimulationSpec s, const std::string& key) {
    try {
      (void)make_simulation(s);
      FAIL() << "accepted a bad " << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  SimulationSpec s = small_spec(3, RuleKind::constant, ThermostatKind::white_noise);
  s.dimension = 4;
  expect_key(s, "system.d");
  s = small_spec(3, RuleKind::constant, ThermostatKind::white_noise);
  s.r = 1.2;
  expect_key(s, "production.r");
  s = small_spec(3, RuleKind::constant, ThermostatKind::white_noise);
  s.white_noise.dt = -1.0;
  expect_key(s, "thermostat.dt");
  EXPECT_THROW(parse_thermostat("andersen"), std::invalid_argument);
  EXPECT_THROW(parse_rule("viscoelastic"), std::invalid_argument);
}

}  // namespace
}  // namespace haff::md
