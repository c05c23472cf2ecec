#pragma once
// What a thermostat is: the concept both solvers require of their Thermostat parameter
// (md/thermostats/none.hpp documents each member). A thermostat acts on all particles at scheduled
// times (global actions) or on single particles at their own times (particle events); it never
// measures.

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "md/common/enumerations.hpp"
#include "md/common/parameter_key.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// What a thermostat is built from: every thermostat's parameters in one struct, filled from a
// configuration by md/run/solvers.hpp (thermostat_parameters). A thermostat reads the members it
// needs and declares their keys in `keys`; one with a new parameter adds it here and there.
struct ThermostatParameters {
  double A = 0.001;  // noise strength (the paper: 0.001)
  double dt = 1.0;   // time between kicks (see md/thermostats/defaults.hpp)
  NoiseDistribution noise = NoiseDistribution::uniform;
  // How the kicks act on a mixture's species (md/dsmc/simulation.hpp applies it; one species: no
  // effect).
  NoiseScaling scaling = NoiseScaling::force;
  bool remove_centre_of_mass = true;
  std::uint64_t seed = 1;
  std::uint32_t realisation = 0;

  // The noise thermostats' preconditions.
  void validate() const {
    if (!(A > 0.0) || !std::isfinite(A))
      throw std::invalid_argument(fmt::format("the noise strength A must be a positive number, got {}", A));
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw std::invalid_argument(fmt::format("the kick interval dt must be a positive number, got {}", dt));
  }
};

// The keys of the white-noise thermostats: the noise strength, the kick interval (required; the
// configuration's default is 0.1 mean free times at the steady temperature, md/config/validate.cpp)
// and the distribution of the increments.
inline constexpr ParameterKey noise_strength_key{"thermostat.A", Need::optional, "0.01"};
inline constexpr ParameterKey kick_interval_key{"thermostat.dt", Need::required, "0.05"};
inline constexpr ParameterKey noise_distribution_key{"thermostat.noise", Need::optional, "\"gaussian\""};
// How global kicks act on a mixture's species ("force" or "velocity").
inline constexpr ParameterKey noise_scaling_key{"thermostat.noise_scaling", Need::optional, "\"force\""};

template <class T, int D>
concept ThermostatFor = requires(T thermostat, const T& cthermostat, std::uint32_t i, double t, Vec<D>& v,
                                 StateArrays& out, const StateArrays& in, const std::vector<std::uint32_t>& ids) {
  { T::name } -> std::convertible_to<const char*>;
  { T::keys.size() } -> std::convertible_to<std::size_t>;  // the configuration keys it reads
  requires std::constructible_from<T, const ThermostatParameters&>;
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
