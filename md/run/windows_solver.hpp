#pragma once
// The windowed engine (md/edmd/windows/engine.hpp) in the run driver: built, restored and
// reconfigured like the cell engine (md/run/solvers.hpp), and the rule that picks between the two
// schemes (engine.scheme).

#include <cstdint>
#include <memory>

#include "md/config/config.hpp"
#include "md/config/engine_scheme.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/run/solvers.hpp"

namespace haff::md::run {

// The scheme engine.scheme chooses (md/config/engine_scheme.hpp).
using config::uses_windows;

template <int D, class Rule, class Thermostat>
struct SolverOps<windows::Engine<D, Rule, Thermostat>> {
  using Sim = windows::Engine<D, Rule, Thermostat>;
  static constexpr int dimension = D;

  static std::unique_ptr<Sim> build(const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(engine_initial_state<D>(c, r), make_rule<Rule>(c), make_thermostat<Thermostat>(c, r));
  }
  static std::unique_ptr<Sim> restore(const StateArrays& s, const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(s, make_rule<Rule>(c), make_thermostat<Thermostat>(c, r));
  }
  static void start_production(Sim& sim, const config::RunConfig& c) { start_production_rule(sim.rule(), c); }
};

}  // namespace haff::md::run
