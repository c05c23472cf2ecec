#pragma once
// No thermostat: free cooling (the homogeneous cooling state). It compiles to nothing in the
// event loop: the engine tests the two compile-time flags below with `if constexpr`.
//
// The thermostat interface (see docs/engine.md, "Thermostats"), used by md/edmd/engine.hpp:
//   static constexpr bool has_global_actions;   // acts on all particles at scheduled times
//   static constexpr bool has_particle_events;  // acts on single particles at their own times
//   Global actions (if has_global_actions):
//     double next_global_time() const;            // never when none is scheduled
//     void begin_global(double t);                // before the per-particle pass
//     void kick(std::uint32_t id, Vec<D>& v);     // per particle, in memory order
//     bool removes_centre_of_mass() const;        // the engine then subtracts the mean velocity
//     void end_global();                          // schedules the next action
//     static constexpr bool global_action_changes_all;  // lets the engine predict only up to the
//                                                 // next action (all predictions are redone there)
//   Particle events (if has_particle_events):
//     double particle_time(std::uint32_t i) const;                    // next action on particle i
//     void particle_kick(std::uint32_t i, std::uint32_t id, Vec<D>& v, double t);  // and reschedule
//   Life cycle: start(t, ids), stop(), shift_time(t0), permute(new_to_old), save(StateArrays&),
//     load(const StateArrays&, N).

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"
#include "md/thermostats/thermostat.hpp"

namespace haff::md {

template <int D>
struct NoThermostat {
  static constexpr const char* name = "none";
  static constexpr std::array<ParameterKey, 0> keys{};
  static constexpr bool has_global_actions = false;
  static constexpr bool has_particle_events = false;
  static constexpr bool global_action_changes_all = false;

  NoThermostat() = default;
  explicit NoThermostat(const ThermostatParameters&) {}

  [[nodiscard]] double next_global_time() const { return std::numeric_limits<double>::infinity(); }
  void begin_global(double) {}
  void kick(std::uint32_t, Vec<D>&) {}
  [[nodiscard]] bool removes_centre_of_mass() const { return false; }
  void end_global() {}
  [[nodiscard]] double particle_time(std::uint32_t) const { return std::numeric_limits<double>::infinity(); }
  void particle_kick(std::uint32_t, std::uint32_t, Vec<D>&, double) {}

  void start(double, const std::vector<std::uint32_t>&) {}
  void stop() {}
  void shift_time(double) {}
  void permute(const std::vector<std::uint32_t>&) {}
  void save(StateArrays&) const {}
  void load(const StateArrays&, std::size_t) {}
};

}  // namespace haff::md
