#pragma once
// The event-driven cases of the instruction-set probe, one set per scheme: every rule, both
// dimensions and every thermostat appear at least once. 500 particles, a few thousand collisions
// each: enough for round-off of any kind to reach the state (it grows about 20x per collision).

#include <cstdio>
#include <string>

#include "md/common/stop.hpp"
#include "md/init/initial_state.hpp"
#include "md/rules/rule_list.hpp"
#include "md/thermostats/thermostat_list.hpp"
#include "tests/regression/isa/probe.hpp"

namespace haff::md::isa_probe {

inline ThermostatParameters noise() {
  ThermostatParameters p;
  p.A = 0.01;
  p.seed = 3;
  return p;
}

template <template <int, class, class> class Scheme, int D, class Rule, class Thermostat>
void engine_case(std::FILE* out, const std::string& name, const Rule& rule, const Thermostat& thermostat) {
  const auto init = make_initial_state<D>(500, D == 3 ? 0.05 : 0.1, Placement::random, 1.0, 7);
  Scheme<D, Rule, Thermostat> engine(init, rule, thermostat);
  engine.start_thermostat();
  engine.run(StopCondition::at_tau(12.0));
  dump(out, name, engine.save_state());
}

template <template <int, class, class> class Scheme>
void engine_cases(std::FILE* out, const std::string& scheme) {
  engine_case<Scheme, 3>(out, scheme + " 3D constant white-noise", ConstantRestitution(0.9), WhiteNoise<3>(noise()));
  engine_case<Scheme, 2>(out, scheme + " 2D tc free", TCModel(0.7, 1e-3), NoThermostat<2>{});
  engine_case<Scheme, 3>(out, scheme + " 3D rough poisson", RoughSpheres<3>(0.9, 0.4, 0.4),
                         WhiteNoisePoisson<3>(noise()));
  engine_case<Scheme, 2>(out, scheme + " 2D viscoelastic white-noise", ViscoelasticRestitution(0.3),
                         WhiteNoise<2>(noise()));
}

}  // namespace haff::md::isa_probe
