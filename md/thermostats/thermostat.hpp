#pragma once
// What a thermostat is: the concept both solvers require of their Thermostat parameter
// (md/thermostats/none.hpp documents each member). A thermostat acts on all particles at scheduled
// times (global actions) or on single particles at their own times (particle events); it never
// measures.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

template <class T, int D>
concept ThermostatFor = requires(T thermostat, const T& cthermostat, std::uint32_t i, double t, Vec<D>& v,
                                 StateArrays& out, const StateArrays& in, const std::vector<std::uint32_t>& ids) {
  { T::name } -> std::convertible_to<const char*>;
  { T::has_global_actions } -> std::convertible_to<bool>;
  { T::has_particle_events } -> std::convertible_to<bool>;
  { T::global_action_changes_all } -> std::convertible_to<bool>;
  { cthermostat.next_global_time() } -> std::convertible_to<double>;
  thermostat.begin_global(t);
  thermostat.kick(i, v);
  { cthermostat.removes_centre_of_mass() } -> std::convertible_to<bool>;
  thermostat.end_global();
  { cthermostat.particle_time(i) } -> std::convertible_to<double>;
  thermostat.particle_kick(i, i, v, t);
  thermostat.start(t, ids);
  thermostat.stop();
  thermostat.shift_time(t);
  thermostat.permute(ids);
  cthermostat.save(out);
  thermostat.load(in, std::size_t{});
};

}  // namespace haff::md
