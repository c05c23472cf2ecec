#pragma once
// The one place where a run configuration chooses the engine's compile-time types: dimension,
// collision rule and thermostat. Everything else in md/run/ is written once for any
// Engine<D, Rule, Thermostat>.
//
// A new thermostat (md/thermostats/) plugs in here: one `case` in dispatch_thermostat(), one
// make_thermostat() overload that builds it from the configuration, and its Engine instances in
// md/engine_instances.hpp.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "md/config/config.hpp"
#include "md/engine_instances.hpp"

namespace haff::md::run {

// A configuration that is valid but asks for something this build does not have.
class Unavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class Rule>
struct RuleTag {};

// The production rule with restitution r (r = 1 for the elastic equilibration).
inline ConstantRestitution make_rule(RuleTag<ConstantRestitution>, const config::RunConfig&, double r) {
  return ConstantRestitution(r);
}
inline TCModel make_rule(RuleTag<TCModel>, const config::RunConfig& c, double r) {
  return TCModel(r, c.production.t_c.value_or(0.0));
}

template <class Thermostat>
struct ThermostatTag {};

// The production thermostat of one realisation (its random stream is keyed on seed and
// realisation). The engine only starts it when production begins.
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
  p.noise = c.thermostat.noise == config::NoiseDistribution::gaussian ? NoiseDistribution::gaussian
                                                                        : NoiseDistribution::uniform;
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

template <int D, class Rule, class F>
decltype(auto) dispatch_thermostat(const config::RunConfig& c, F&& f) {
  switch (c.thermostat.kind) {
    case config::ThermostatKind::none:
      return f.template operator()<D, Rule, NoThermostat<D>>();
    case config::ThermostatKind::white_noise:
      return f.template operator()<D, Rule, WhiteNoise<D>>();
    case config::ThermostatKind::white_noise_poisson:
      return f.template operator()<D, Rule, WhiteNoisePoisson<D>>();
  }
  throw std::logic_error("unknown thermostat kind");
}

template <int D, class F>
decltype(auto) dispatch_rule(const config::RunConfig& c, F&& f) {
  if (c.production.rule == config::CollisionRule::tc) return dispatch_thermostat<D, TCModel>(c, f);
  return dispatch_thermostat<D, ConstantRestitution>(c, f);
}

// Calls f.template operator()<D, Rule, Thermostat>() for the configuration's types; throws
// Unavailable for a valid choice that is not built in.
template <class F>
decltype(auto) dispatch(const config::RunConfig& c, F&& f) {
  if (c.system.d == 2) return dispatch_rule<2>(c, f);
  if (c.system.d != 3) throw std::invalid_argument(fmt::format("system.d must be 2 or 3, got {}", c.system.d));
  return dispatch_rule<3>(c, f);
}

// Throws Unavailable unless this build can run the configuration.
inline void check_available(const config::RunConfig& c) {
  dispatch(c, []<int D, class Rule, class Thermostat>() {});
}

}  // namespace haff::md::run
