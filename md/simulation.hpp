#pragma once
// A simulation chosen at run time: the dimension, collision rule and thermostat of a
// configuration select one Engine<D, Rule, Thermostat> instantiation, and Simulation gives it one
// run-time interface (virtual calls at the edges only: per run, per sample, never per event).
// This is what `haff run` builds from a parsed configuration (md/config/), and what its
// checkpoints (md/io/) save and restore.
//
//   SimulationSpec spec;            // filled from the configuration
//   auto sim = make_simulation(spec);
//   start_production(*sim, 100.0);  // the paper's protocol: elastic to tau = 100, reset, r, thermostat
//   sim->add_observer(my_observer_3d);
//   sim->run(StopCondition::at_tau(1000));
//   StateArrays checkpoint = sim->save_state();   // ... later:
//   auto again = restore_simulation(checkpoint);   // continues bit for bit

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "md/config/config.hpp"
#include "md/counters.hpp"
#include "md/engine.hpp"
#include "md/init/initial_state.hpp"
#include "md/observers/observer.hpp"
#include "md/state_arrays.hpp"
#include "md/stop.hpp"
#include "md/thermostats/white_noise.hpp"

namespace haff::md {

// The configuration's enumerations (md/config/config.hpp), so that a run configured from TOML and
// a Simulation built in code name rules and thermostats alike.
using RuleKind = config::CollisionRule;
using ThermostatKind = config::ThermostatKind;

// Parse the configuration's names; throw std::invalid_argument naming the key otherwise.
RuleKind parse_rule(std::string_view value, std::string_view key = "production.rule");
ThermostatKind parse_thermostat(std::string_view value, std::string_view key = "thermostat.kind");
const char* to_string(RuleKind k);
const char* to_string(ThermostatKind k);

struct SimulationSpec {
  int dimension = 3;
  std::size_t N = 1000;
  double number_density = 0.02;   // used when box_edges is empty (cubic box)
  std::vector<double> box_edges;  // explicit box (dimension entries)
  double sigma = 1.0;
  double mass = 1.0;
  std::uint64_t seed = 1;
  std::uint64_t realisation = 0;
  Placement placement = Placement::random;
  VelocityDistribution velocities = VelocityDistribution::gaussian;
  double T0 = 1.0;
  RuleKind rule = RuleKind::constant;
  double r = 1.0;   // restitution of the production phase
  double tc = 0.0;  // TC model contact duration
  ThermostatKind thermostat = ThermostatKind::none;
  WhiteNoiseParameters white_noise{};  // seed and realisation are taken from the fields above
  EngineOptions engine{};

  // Throws std::invalid_argument naming the key when a value is out of range.
  void validate() const;
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  [[nodiscard]] virtual int dimension() const = 0;
  [[nodiscard]] virtual RuleKind rule_kind() const = 0;
  [[nodiscard]] virtual ThermostatKind thermostat_kind() const = 0;

  virtual RunResult run(const StopCondition& stop) = 0;
  virtual void reset_clock() = 0;
  virtual void set_restitution(double r) = 0;
  virtual void start_thermostat() = 0;
  virtual void stop_thermostat() = 0;

  // Observers of the simulation's dimension; the other overload throws std::logic_error.
  virtual void add_observer(Observer<2>& o) = 0;
  virtual void add_observer(Observer<3>& o) = 0;
  virtual void clear_observers() = 0;

  [[nodiscard]] virtual StateArrays save_state() const = 0;
  [[nodiscard]] virtual double time() const = 0;
  [[nodiscard]] virtual double tau() const = 0;
  [[nodiscard]] virtual const Counters& counters() const = 0;
  [[nodiscard]] virtual double temperature() const = 0;
  [[nodiscard]] virtual std::size_t size() const = 0;
  [[nodiscard]] virtual std::size_t memory_bytes() const = 0;
  [[nodiscard]] virtual OverlapReport check_overlaps() const = 0;
  // Read-only view at the current time (throws std::logic_error for the wrong dimension).
  [[nodiscard]] virtual View<2> view2() const = 0;
  [[nodiscard]] virtual View<3> view3() const = 0;
};

// Draws the initial state of the spec (placement, velocities at T0) and builds the engine with
// the production restitution r (call start_production for the paper's protocol).
std::unique_ptr<Simulation> make_simulation(const SimulationSpec& spec);
// Restores a simulation saved with save_state(); the kinds are read from the state.
std::unique_ptr<Simulation> restore_simulation(const StateArrays& state, const EngineOptions& options = {});

// The paper's protocol: elastic collisions (r = 1, no thermostat) up to tau = equilibration_tau,
// then t and tau reset to 0, the restitution set to r and the thermostat started.
void start_production(Simulation& sim, double equilibration_tau, double r);

}  // namespace haff::md
