#pragma once
// How the run driver (md/run/realisation.cpp) builds, restores and reconfigures each solver.
// The driver is written once for any simulation type with the engine's interface (run(stop),
// reset_clock(), start_thermostat(), add_observer(), view(), counters(), save_state()); the few
// things that differ between the event-driven schemes (md/edmd/frame.hpp: the cell engine and the
// windowed one, one SolverOps for both) and the DSMC solver (md/dsmc/simulation.hpp) are the
// specialisations of SolverOps below.
//
// Both solvers start realisation k from the same velocities, md::draw_velocities(N, initial.velocity,
// T0, m, system.seed, k), so that EDMD and DSMC ensembles differ only by their dynamics; the
// engine also places the particles (md::make_initial_state), DSMC has no positions.

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "md/common/state_arrays.hpp"
#include "md/config/config.hpp"
#include "md/config/schema.hpp"
#include "md/config/species.hpp"
#include "md/dsmc/instances.hpp"
#include "md/edmd/frame.hpp"
#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/init/velocities.hpp"
#include "theory/closed_form/mixture_statics.hpp"

namespace haff::md::run {

// The parameters of a rule in production or in the elastic equilibration: every key the rule
// declares (Rule::keys, md/common/parameter_key.hpp) at its configured value, or in the
// equilibration at its elastic value where it has one (r = 1, smooth, b = 0). A key the
// configuration leaves out reads as its `absent` value.
template <class Rule>
RuleParameters rule_parameters(const config::RunConfig& c, bool production) {
  RuleParameters p;
  for (const ParameterKey& key : Rule::keys) {
    auto values = config::numbers_of(c, key.path);
    if (!values) continue;
    if (!production && key.elastic) std::fill(values->begin(), values->end(), *key.elastic);
    p.set(key.path, std::move(*values));
  }
  return p;
}

// The production thermostat's parameters for one realisation (its random stream is keyed on the
// run's seed and the realisation index). The solver only starts it when production begins.
inline ThermostatParameters thermostat_parameters(const config::RunConfig& c, std::int64_t realisation) {
  ThermostatParameters p;
  p.A = c.thermostat.A;
  p.dt = c.thermostat.dt.value_or(p.dt);  // set whenever the thermostat kicks (md/config/validate.cpp)
  p.noise = c.thermostat.noise;
  p.scaling = c.thermostat.noise_scaling;
  p.seed = static_cast<std::uint64_t>(c.system.seed);
  p.realisation = static_cast<std::uint32_t>(realisation);
  return p;
}

// Both solvers build their rule and thermostat from these: Rule(rule_parameters(...)),
// Thermostat(thermostat_parameters(...)) (the concepts in md/rules/rule.hpp and
// md/thermostats/thermostat.hpp require the constructors).
template <class Rule>
Rule make_rule(const config::RunConfig& c) {
  return Rule(rule_parameters<Rule>(c, false));
}

// Switches a solver's rule, built for the equilibration, to production's parameters.
template <class Rule>
void start_production_rule(Rule& rule, const config::RunConfig& c) {
  rule.set_parameters(rule_parameters<Rule>(c, true));
}
template <class Thermostat>
Thermostat make_thermostat(const config::RunConfig& c, std::int64_t realisation) {
  return Thermostat(thermostat_parameters(c, realisation));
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
    if (!c.dsmc.chi && !c.system.has_species())
      throw std::invalid_argument("dsmc.chi is not set (a resolved configuration has it)");
    p.chi = c.dsmc.chi.value_or(1.0);  // a mixture's pairs have their own (below)
  } else {
    if (!c.dsmc.maxwell_frequency)
      throw std::invalid_argument("dsmc.maxwell_frequency is not set (a resolved configuration has it)");
    p.maxwell_frequency = *c.dsmc.maxwell_frequency;
  }
  p.seed = static_cast<std::uint64_t>(c.system.seed);
  p.realisation = static_cast<std::uint64_t>(realisation);
  p.track_positions = c.dsmc.track_positions;
  if (c.system.has_species()) {
    // A mixture (md/dsmc/simulation_mixture.hpp): each pair's chi_ij from the mixture's contact
    // values at its packing fraction unless dsmc.chi gives every pair's; restitution 1 for the
    // equilibration (start_production sets the configured matrix).
    const config::SpeciesTable t = config::species_table(c);
    const std::size_t S = t.size();
    auto& m = p.mixture;
    m.mass = t.mass;
    m.sigma = t.sigma;
    for (auto k : t.count) m.count.push_back(static_cast<std::uint32_t>(k));
    m.restitution.assign(S * S, 1.0);
    m.scaling = c.thermostat.noise_scaling;
    if (c.dsmc.chi)
      m.chi.assign(S * S, *c.dsmc.chi);
    else
      m.chi = theory::closed_form::mixture_contact_values(static_cast<int>(c.system.d), p.number_density, t.fractions(),
                                                          t.sigma);
    p.mass = t.mean_mass();
    double sigma = 0.0;
    for (std::size_t s = 0; s < S; ++s) sigma += t.fractions()[s] * t.sigma[s];
    p.sigma = sigma;
    p.chi = 1.0;  // unused: every pair has its own
    if (c.dsmc.kernel == config::DsmcKernel::maxwell) m.chi.assign(S * S, 1.0);
  }
  return p;
}

// The initial velocities of realisation r: one species as md::draw_velocities, a mixture with
// md::draw_mixture_velocities (every species at T0, zero momentum with the masses).
template <int D>
std::vector<Vec<D>> dsmc_initial_velocities(const config::RunConfig& c, std::int64_t r) {
  if (!c.system.has_species())
    return draw_velocities<D>(static_cast<std::size_t>(c.system.N), c.initial.velocity, c.initial.T0, c.system.mass,
                              static_cast<std::uint64_t>(c.system.seed), static_cast<std::uint64_t>(r));
  const config::SpeciesTable t = config::species_table(c);
  std::vector<double> masses;
  for (std::size_t s = 0; s < t.size(); ++s)
    masses.insert(masses.end(), static_cast<std::size_t>(t.count[s]), t.mass[s]);
  return draw_mixture_velocities<D>(masses, c.initial.velocity, c.initial.T0, static_cast<std::uint64_t>(c.system.seed),
                                    static_cast<std::uint64_t>(r));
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

// An event-driven scheme: a simulation type that runs in the event-driven frame.
template <class Sim>
concept EventDrivenScheme =
    std::derived_from<Sim, EventFrame<Sim::dimension, typename Sim::rule_type, typename Sim::thermostat_type>>;

// Every event-driven scheme (the cell engine, md/edmd/engine.hpp, and the windowed one,
// md/edmd/windows/engine.hpp): built from the realisation's initial state, with the scheme's
// default options.
template <class Sim>
requires EventDrivenScheme<Sim>
struct SolverOps<Sim> {
  static constexpr int dimension = Sim::dimension;
  using Rule = typename Sim::rule_type;
  using Thermostat = typename Sim::thermostat_type;

  static std::unique_ptr<Sim> build(const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(engine_initial_state<dimension>(c, r), make_rule<Rule>(c),
                                 make_thermostat<Thermostat>(c, r));
  }
  static std::unique_ptr<Sim> restore(const StateArrays& s, const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(s, make_rule<Rule>(c), make_thermostat<Thermostat>(c, r));
  }
  static void start_production(Sim& sim, const config::RunConfig& c) {
    if (c.system.boundary != config::Boundary::periodic)
      throw std::invalid_argument(
          "system.boundary = \"lees-edwards\": the event-driven engines do not have "
          "Lees-Edwards boundaries yet (md/config/validate.cpp refuses it)");
    start_production_rule(sim.rule(), c);
  }
};

// DSMC of the homogeneous Boltzmann-Enskog equation.
template <int D, class Kernel, class Thermostat, class Rule>
struct SolverOps<dsmc::Simulation<D, Kernel, Thermostat, Rule>> {
  using Sim = dsmc::Simulation<D, Kernel, Thermostat, Rule>;
  static constexpr int dimension = D;

  static std::unique_ptr<Sim> build(const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(dsmc_initial_velocities<D>(c, r), dsmc_parameters(c, r),
                                 make_thermostat<Thermostat>(c, r), make_rule<Rule>(c));
  }
  static std::unique_ptr<Sim> restore(const StateArrays& s, const config::RunConfig& c, std::int64_t r) {
    return std::make_unique<Sim>(s, make_thermostat<Thermostat>(c, r), make_rule<Rule>(c));
  }
  // Production: the rule's parameters (a mixture's restitution matrix) and, with Lees-Edwards
  // boundaries, the shear (the equilibration is unsheared).
  static void start_production(Sim& sim, const config::RunConfig& c) {
    start_production_rule(sim.rule(), c);
    if (c.system.has_species()) sim.set_restitution_matrix(config::species_table(c).restitution);
    if (c.system.boundary == config::Boundary::lees_edwards) {
      if (!c.system.shear_rate)
        throw std::invalid_argument("system.shear_rate is not set (a valid configuration has it)");
      sim.start_shear(*c.system.shear_rate);
    }
  }
};

}  // namespace haff::md::run
