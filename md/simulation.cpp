#include "md/simulation.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "md/engine_instances.hpp"

namespace haff::md {

RuleKind parse_rule(std::string_view value, std::string_view key) {
  return config::parse_name<RuleKind>(value, key);
}
ThermostatKind parse_thermostat(std::string_view value, std::string_view key) {
  return config::parse_name<ThermostatKind>(value, key);
}
const char* to_string(RuleKind k) {
  return config::name(k);
}
const char* to_string(ThermostatKind k) {
  return config::name(k);
}

void SimulationSpec::validate() const {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument(fmt::format("system.d must be 2 or 3, got {}", dimension));
  if (N < 2) throw std::invalid_argument(fmt::format("system.N must be at least 2, got {}", N));
  if (box_edges.empty() && !(number_density > 0.0 && std::isfinite(number_density)))
    throw std::invalid_argument(fmt::format("system.n must be a positive number, got {}", number_density));
  if (!box_edges.empty() && box_edges.size() != static_cast<std::size_t>(dimension))
    throw std::invalid_argument(fmt::format("system.box must have {} edges, got {}", dimension, box_edges.size()));
  for (double L : box_edges)
    if (!(L > 0.0)) throw std::invalid_argument(fmt::format("system.box edges must be positive, got {}", L));
  if (!(sigma > 0.0)) throw std::invalid_argument(fmt::format("system.sigma must be positive, got {}", sigma));
  if (!(mass > 0.0)) throw std::invalid_argument(fmt::format("system.mass must be positive, got {}", mass));
  if (!(T0 > 0.0)) throw std::invalid_argument(fmt::format("initial.T0 must be positive, got {}", T0));
  if (!(r > 0.0 && r <= 1.0)) throw std::invalid_argument(fmt::format("production.r must lie in (0, 1], got {}", r));
  if (!(tc >= 0.0)) throw std::invalid_argument(fmt::format("production.tc must be >= 0, got {}", tc));
  if (thermostat != ThermostatKind::none) white_noise.validate();
}

namespace {

template <int D, class Rule, class Thermo>
class SimulationOf final : public Simulation {
 public:
  using E = Engine<D, Rule, Thermo>;
  template <class... Args>
  explicit SimulationOf(RuleKind rk, ThermostatKind tk, Args&&... args)
      : rule_kind_(rk), thermo_kind_(tk), e_(std::forward<Args>(args)...) {}

  int dimension() const override { return D; }
  RuleKind rule_kind() const override { return rule_kind_; }
  ThermostatKind thermostat_kind() const override { return thermo_kind_; }
  RunResult run(const StopCondition& stop) override { return e_.run(stop); }
  void reset_clock() override { e_.reset_clock(); }
  void set_restitution(double r) override { e_.rule().set_restitution(r); }
  void start_thermostat() override { e_.start_thermostat(); }
  void stop_thermostat() override { e_.stop_thermostat(); }
  void add_observer(Observer<2>& o) override {
    if constexpr (D == 2) {
      e_.add_observer(o);
    } else {
      (void)o;
      throw std::logic_error("a 2D observer cannot watch a 3D simulation");
    }
  }
  void add_observer(Observer<3>& o) override {
    if constexpr (D == 3) {
      e_.add_observer(o);
    } else {
      (void)o;
      throw std::logic_error("a 3D observer cannot watch a 2D simulation");
    }
  }
  void clear_observers() override { e_.clear_observers(); }
  StateArrays save_state() const override {
    StateArrays s = e_.save_state();
    s.put_scalar("simulation/rule", static_cast<std::int64_t>(rule_kind_));
    s.put_scalar("simulation/thermostat", static_cast<std::int64_t>(thermo_kind_));
    return s;
  }
  double time() const override { return e_.time(); }
  double tau() const override { return e_.tau(); }
  const Counters& counters() const override { return e_.counters(); }
  double temperature() const override { return e_.view().temperature(); }
  std::size_t size() const override { return e_.size(); }
  std::size_t memory_bytes() const override { return e_.memory_bytes(); }
  OverlapReport check_overlaps() const override { return e_.check_overlaps(); }
  View<2> view2() const override {
    if constexpr (D == 2) return e_.view();
    throw std::logic_error("view2() of a 3D simulation");
  }
  View<3> view3() const override {
    if constexpr (D == 3) return e_.view();
    throw std::logic_error("view3() of a 2D simulation");
  }

 private:
  RuleKind rule_kind_;
  ThermostatKind thermo_kind_;
  E e_;
};

WhiteNoiseParameters thermostat_parameters(const SimulationSpec& s) {
  WhiteNoiseParameters p = s.white_noise;
  p.seed = s.seed;
  p.realisation = static_cast<std::uint32_t>(s.realisation);
  return p;
}

// Calls f with default-constructed tags of the rule and thermostat types of (rule, thermostat).
template <int D, class F>
auto dispatch(RuleKind rule, ThermostatKind thermo, F&& f) {
  auto with_rule = [&](auto thermo_tag) {
    using Th = decltype(thermo_tag);
    return rule == RuleKind::constant ? f(ConstantRestitution{}, Th{}) : f(TCModel(1.0, 0.0), Th{});
  };
  switch (thermo) {
    case ThermostatKind::none:
      return with_rule(NoThermostat<D>{});
    case ThermostatKind::white_noise:
      return with_rule(WhiteNoise<D>{});
    default:
      return with_rule(WhiteNoisePoisson<D>{});
  }
}

template <int D>
std::unique_ptr<Simulation> make_typed(const SimulationSpec& s) {
  Box<D> box;
  if (s.box_edges.empty()) {
    box = cubic_box_for_density<D>(s.N, s.number_density);
  } else {
    for (int k = 0; k < D; ++k) box.edge[k] = s.box_edges[static_cast<std::size_t>(k)];
  }
  const InitialState<D> init =
      make_initial_state<D>(box, s.N, s.sigma, s.mass, s.placement, s.velocities, s.T0, s.seed, s.realisation);
  const WhiteNoiseParameters wp = thermostat_parameters(s);
  return dispatch<D>(s.rule, s.thermostat, [&](auto rule_tag, auto thermo_tag) -> std::unique_ptr<Simulation> {
    using R = decltype(rule_tag);
    using Th = decltype(thermo_tag);
    R rule = [&] {
      if constexpr (std::is_same_v<R, TCModel>) {
        return TCModel(s.r, s.tc);
      } else {
        return ConstantRestitution(s.r);
      }
    }();
    Th thermo = [&] {
      if constexpr (std::is_same_v<Th, NoThermostat<D>>) {
        return Th{};
      } else {
        return Th(wp);
      }
    }();
    return std::make_unique<SimulationOf<D, R, Th>>(s.rule, s.thermostat, init, std::move(rule), std::move(thermo),
                                                    s.engine);
  });
}

template <int D>
std::unique_ptr<Simulation> restore_typed(const StateArrays& state, RuleKind rk, ThermostatKind tk,
                                          const EngineOptions& options) {
  return dispatch<D>(rk, tk, [&](auto rule_tag, auto thermo_tag) -> std::unique_ptr<Simulation> {
    using R = decltype(rule_tag);
    using Th = decltype(thermo_tag);
    return std::make_unique<SimulationOf<D, R, Th>>(rk, tk, state, R(rule_tag), Th{}, options);
  });
}

}  // namespace

std::unique_ptr<Simulation> make_simulation(const SimulationSpec& spec) {
  spec.validate();
  return spec.dimension == 3 ? make_typed<3>(spec) : make_typed<2>(spec);
}

std::unique_ptr<Simulation> restore_simulation(const StateArrays& state, const EngineOptions& options) {
  const auto d = state.scalar<std::int64_t>("engine/dimension");
  const auto rk = static_cast<RuleKind>(state.scalar<std::int64_t>("simulation/rule"));
  const auto tk = static_cast<ThermostatKind>(state.scalar<std::int64_t>("simulation/thermostat"));
  if (d == 3) return restore_typed<3>(state, rk, tk, options);
  if (d == 2) return restore_typed<2>(state, rk, tk, options);
  throw std::runtime_error("checkpoint: engine/dimension must be 2 or 3");
}

void start_production(Simulation& sim, double equilibration_tau, double r) {
  sim.stop_thermostat();
  sim.set_restitution(1.0);
  if (equilibration_tau > 0.0) sim.run(StopCondition::at_tau(equilibration_tau));
  sim.reset_clock();
  sim.set_restitution(r);
  sim.start_thermostat();
}

}  // namespace haff::md
