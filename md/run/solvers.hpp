#pragma once
// How the run driver (md/run/realisation.cpp) builds, restores and reconfigures each solver.
// The driver is written once for any simulation type with the engine's interface (run(stop),
// reset_clock(), start_thermostat(), add_observer(), view(), counters(), save_state()); the few
// things that differ between the event-driven engine (md/edmd/engine.hpp) and the DSMC solver
// (md/dsmc/simulation.hpp) are the specialisations of SolverOps below.
//
// Both solvers start realisation k from the same velocities, md::draw_velocities(N, initial.velocity,
// T0, m, system.seed, k), so that EDMD and DSMC ensembles differ only by their dynamics; the
// engine also places the particles (md::make_initial_state), DSMC has no positions.

#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "md/common/state_arrays.hpp"
#include "md/config/config.hpp"
#include "md/dsmc/instances.hpp"
#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/init/velocities.hpp"

namespace haff::md::run {

template <class Rule>
struct RuleTag {};

// The production rule with restitution r (r = 1 for the elastic equilibration).
inline ConstantRestitution make_rule(RuleTag<ConstantRestitution>, const config::RunConfig&, double r) {
  return ConstantRestitution(r);
}
inline TCModel make_rule(RuleTag<TCModel>, const config::RunConfig& c, double r) {
  return TCModel(r, c.production.t_c.value_or(0.0));
}
// The viscoelastic rule runs the equilibration elastically (b = 0) and gets its material constant
// when production starts (start_production_rule).
inline ViscoelasticRestitution make_rule(RuleTag<ViscoelasticRestitution>, const config::RunConfig& c, double r) {
  ViscoelasticRestitution rule(0.0, c.production.t_c.value_or(0.0));
  rule.set_restitution(r);
  return rule;
}

// Switches a rule from the elastic equilibration to production.
template <class Rule>
void start_production_rule(Rule& rule, const config::RunConfig& c) {
  rule.set_restitution(c.production.r);
}
inline void start_production_rule(ViscoelasticRestitution& rule, const config::RunConfig& c) {
  if (!c.production.viscoelastic_b)
    throw std::invalid_argument("production.viscoelastic_b is not set (a validated configuration has it)");
  rule.set_material_constant(*c.production.viscoelastic_b);
}

template <class Thermostat>
struct ThermostatTag {};

// The production thermostat of one realisation (its random stream is keyed on seed and
// realisation). The solver only starts it when production begins.
template <int D>
NoThermostat<D> make_thermostat(ThermostatTag<NoThermostat<D>>, const config::RunConfig&, std::int64_t) {
  return {};
}

// Kick parameters from the (resolved, validated) configuration; the stream is keyed on the run's
// seed and the realisation index.
inline WhiteNoiseParameters kick_parameters(const config::RunConfig& c, std::int64_t realisation) {
  if (!c.thermostat.dt) throw std::invalid_argument("thermostat.dt is not set (a validated configuration has it)");
  WhiteNoiseParameters p;
  p.A = c.thermostat.A;
  p.dt = *c.thermostat.dt;
  p.noise = c.thermostat.noise;
  p.seed = static_cast<std::uint64_t>(c.system.seed);
  p.realisation = static_cast<std::uint32_t>(realisation);
  return p;
}
template <int D>
WhiteNoise<D> make_thermostat(ThermostatTag<WhiteNoise<D>>, const config::RunConfig& c, std::int64_t realisation) {
  return WhiteNoise<D>(kick_parameters(c, realisation));
}
template <int D>
WhiteNoisePoisson<D> make_thermostat(ThermostatTag<WhiteNoisePoisson<D>>, const config::RunConfig& c,
                                     std::int64_t realisation) {
  return WhiteNoisePoisson<D>(kick_parameters(c, realisation));
}

// DSMC parameters of realisation `realisation` from a resolved configuration (md/config/validate.cpp
// resolves dsmc.chi and dsmc.maxwell_frequency), with restitution 1 for the equilibration.
inline dsmc::Parameters dsmc_parameters(const config::RunConfig& c, std::int64_t realisation) {
  dsmc::Parameters p;
  p.number_density = c.system.number_density();
  p.sigma = c.system.sigma;
  p.mass = c.system.mass;
  p.restitution = 1.0;
  if (c.dsmc.kernel == config::DsmcKernel::hard_sphere) {
    if (!c.dsmc.chi) throw std::invalid_argument("dsmc.chi is not set (a resolved configuration has it)");
    p.chi = *c.dsmc.chi;
  } else {
    if (!c.dsmc.maxwell_frequency)
      throw std::invalid_argument("dsmc.maxwell_frequency is not set (a resolved configuration has it)");
    p.maxwell_frequency = *c.dsmc.maxwell_frequency;
  }
  p.seed = static_cast<std::uint64_t>(c.system.seed);
  p.realisation = static_cast<std::uint64_t>(realisation);
  p.track_positions = c.dsmc.track_positions;
  return p;
}

// The initial state of realisation r of an event-driven run (either engine scheme).
template <int D>
InitialState<D> engine_initial_state(const config::RunConfig& c, std::int64_t r) {
  Box<D> box;
  const auto edges = c.system.box_edges();
  for (int k = 0; k < D; ++k) box.edge[k] = edges[static_cast<std::size_t>(k)];
  return make_initial_state<D>(box, static_cast<std::size_t>(c.system.N), c.system.sigma, c.system.mass,
                               c.initial.placement, c.initial.velocity, c.initial.T0,
                               static_cast<std::uint64_t>(c.system.seed), static_cast<std::uint64_t>(r));
}

template <class Simulation>
struct SolverOps;

// The event-driven engine.
template <int D, class Rule, class Thermostat>
struct SolverOps<Engine<D, Rule, Thermostat>> {
  using Sim = Engine<D, Rule, Thermostat>;
  static constexpr int dimension = D;

  static std::unique_ptr<Sim> build(const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(engine_initial_state<D>(c, r), make_rule(RuleTag<Rule>{}, c, 1.0),
                                 make_thermostat(ThermostatTag<Thermostat>{}, c, r));
  }
  static std::unique_ptr<Sim> restore(const StateArrays& s, const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(s, make_rule(RuleTag<Rule>{}, c, 1.0),
                                 make_thermostat(ThermostatTag<Thermostat>{}, c, r));
  }
  static void set_restitution(Sim& sim, double r) { sim.rule().set_restitution(r); }
  static void start_production(Sim& sim, const config::RunConfig& c) { start_production_rule(sim.rule(), c); }
};

// DSMC of the homogeneous Boltzmann-Enskog equation.
template <int D, class Kernel, class Thermostat>
struct SolverOps<dsmc::Simulation<D, Kernel, Thermostat>> {
  using Sim = dsmc::Simulation<D, Kernel, Thermostat>;
  static constexpr int dimension = D;

  static std::unique_ptr<Sim> build(const config::RunConfig& c, std::int64_t r) {
    const auto v =
        draw_velocities<D>(static_cast<std::size_t>(c.system.N), c.initial.velocity, c.initial.T0, c.system.mass,
                           static_cast<std::uint64_t>(c.system.seed), static_cast<std::uint64_t>(r));
    return std::make_unique<Sim>(v, dsmc_parameters(c, r), make_thermostat(ThermostatTag<Thermostat>{}, c, r));
  }
  static std::unique_ptr<Sim> restore(const StateArrays& s, const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(s, make_thermostat(ThermostatTag<Thermostat>{}, c, r));
  }
  static void set_restitution(Sim& sim, double r) { sim.set_restitution(r); }
  static void start_production(Sim& sim, const config::RunConfig& c) { sim.set_restitution(c.production.r); }
};

}  // namespace haff::md::run
