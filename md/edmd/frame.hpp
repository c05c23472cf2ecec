#pragma once
// The frame both event-driven schemes run in: the cell engine (md/edmd/engine.hpp) and the
// windowed engine (md/edmd/windows/engine.hpp) derive from it and keep only their own layouts,
// predictions and exactness arguments (docs/engine.md). The frame holds the system (box,
// diameter, mass, N), the rule and the thermostat, the clock and the counters, the observers and
// the marks (md/common/marks.hpp), the inelastic-collapse detector (md/edmd/collapse.hpp) and the
// checkpoint header, and it runs the event loop, run_events(scheme, stop), which asks the scheme
// through a few hooks:
//   next_event()       the next event (particle and time), or none before a time (a window's end)
//   process(event)     take it off the calendar and carry it out
//   after_event()      book-keeping after an event (cells: re-sorting; windows: a fresh window
//                      when the grid's overflow is full)
//   on_empty()         nothing left before the time next_event() named (windows: the next window)
//   global_action(t)   a thermostat's action on every particle at t
// and view_at(t), check_overlaps(), id(i) and partner(i) for samples and messages. A scheme
// declares the frame its friend, so that the hooks stay private.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "md/common/box.hpp"
#include "md/common/counters.hpp"
#include "md/common/initial_state.hpp"
#include "md/common/marks.hpp"
#include "md/common/observer.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/stop.hpp"
#include "md/common/vec.hpp"
#include "md/edmd/collapse.hpp"
#include "md/edmd/options.hpp"
#include "md/edmd/particles.hpp"
#include "md/edmd/predict.hpp"
#include "md/rules/collision_law.hpp"
#include "md/rules/rule.hpp"
#include "md/thermostats/thermostat.hpp"

namespace haff::md {

// What next_event() returns: the particle whose event comes next and its time, or no particle
// and the time before which the scheme has nothing (never, or the end of the current window).
struct NextEvent {
  std::uint32_t particle = no_particle;
  double time = never;
};

template <int D, class Rule, class Thermostat>
class EventFrame {
  static_assert(CollisionRule<Rule>, "Rule must model md::CollisionRule (md/rules/rule.hpp)");
  static_assert(ThermostatFor<Thermostat, D>,
                "Thermostat must model md::ThermostatFor (md/thermostats/thermostat.hpp)");

 public:
  using rule_type = Rule;
  using thermostat_type = Thermostat;
  static constexpr int dimension = D;

  // The rule may be changed between runs (e.g. r = 1 for equilibration, then r): predictions do
  // not depend on it.
  Rule& rule() { return rule_; }
  const Rule& rule() const { return rule_; }
  const Thermostat& thermostat() const { return thermo_; }

  void add_observer(Observer<D>& o) { marks_.add_observer(o); }
  void clear_observers() { marks_.clear_observers(); }

  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] double time() const { return now_; }
  [[nodiscard]] double tau() const { return 2.0 * static_cast<double>(ctr_.collisions) / static_cast<double>(n_); }
  [[nodiscard]] const Counters& counters() const { return ctr_; }
  [[nodiscard]] const Box<D>& box() const { return box_; }
  [[nodiscard]] double sigma() const { return sigma_; }
  [[nodiscard]] double mass() const { return mass_; }
  [[nodiscard]] std::uint64_t total_events() const { return total_events_; }

 protected:
  // From an initial state, checked: at least 2 and fewer than `max_particles` particles (the
  // scheme's limit), positive diameter and mass, finite positions and velocities.
  EventFrame(const InitialState<D>& init, Rule rule, Thermostat thermostat, EngineOptions options,
             std::size_t max_particles, const char* scheme)
      : box_(init.box),
        sigma_(init.sigma),
        sigma2_(init.sigma * init.sigma),
        mass_(init.mass),
        n_(init.positions.size()),
        rule_(std::move(rule)),
        thermo_(std::move(thermostat)),
        options_(options) {
    if (init.positions.size() != init.velocities.size())
      throw std::invalid_argument("initial state: positions and velocities differ in number");
    if (n_ < 2) throw std::invalid_argument(fmt::format("the particle number N must be at least 2, got {}", n_));
    if (n_ >= max_particles)
      throw std::invalid_argument(
          fmt::format("the particle number N must be below {} for the {} scheme", max_particles, scheme));
    if (!(sigma_ > 0.0))
      throw std::invalid_argument(fmt::format("the diameter sigma must be positive, got {}", sigma_));
    if (!(mass_ > 0.0)) throw std::invalid_argument(fmt::format("the mass m must be positive, got {}", mass_));
    for (const auto& v : init.velocities)
      for (double c : v)
        if (!std::isfinite(c)) throw std::invalid_argument("initial state: a velocity is not finite");
    for (const auto& x : init.positions)
      for (double c : x)
        if (!std::isfinite(c)) throw std::invalid_argument("initial state: a position is not finite");
  }
  // For a scheme that restores its state (load_frame_system, load_frame_clock).
  EventFrame(Rule rule, Thermostat thermostat, EngineOptions options)
      : rule_(std::move(rule)), thermo_(std::move(thermostat)), options_(options) {}

  // The initial state must not overlap (checked once the scheme has its structures).
  void reject_overlap(const OverlapReport& o) const {
    if (o.overlapping)
      throw std::invalid_argument(fmt::format("initial state: particles {} and {} overlap (distance {} < sigma {})",
                                              o.id_i, o.id_j, o.min_distance, sigma_));
  }

  // --- the event loop ------------------------------------------------------------------------------
  template <class Scheme>
  RunResult run_events(Scheme& s, const StopCondition& stop) {
    marks_.start(stop);
    refresh_marks();
    StopReason reason{};
    if (ctr_.collisions >= marks_.collisions() && on_collision_mark(s, reason)) return {reason};
    if (marks_.time() <= now_ && on_time_mark(s, now_, reason)) return {reason};
    if (ctr_.events >= stop.events) return {StopReason::events};
    for (;;) {
      const NextEvent e = s.next_event();
      // A mark at the time before which the scheme has nothing comes first (a global thermostat
      // action there starts the scheme's next window itself).
      if (e.particle == no_particle ? e.time >= marks_.time() : e.time > marks_.time()) {
        if (marks_.time() == never) return {StopReason::no_more_events};
        if (on_time_mark(s, marks_.time(), reason)) return {reason};
        continue;
      }
      if (e.particle == no_particle) {
        s.on_empty();
        continue;
      }
      s.process(e);
      // Book-keeping first, so that stopping after this event leaves the state an uninterrupted run
      // has at this point.
      if (collapse_.on_event(e.time, n_)) {
        const std::uint32_t partner = s.partner(e.particle);
        throw InelasticCollapse(
            collapse_.pile_up(e.time, s.id(e.particle), partner == no_particle ? no_particle : s.id(partner)));
      }
      s.after_event();
      if (options_.overlap_check_every != 0 && total_events_ >= next_overlap_check_) {
        next_overlap_check_ = total_events_ + options_.overlap_check_every;
        const OverlapReport o = s.check_overlaps();
        if (o.overlapping)
          throw std::logic_error(fmt::format("overlap check after {} events: particles {} and {} at distance {} < {}",
                                             total_events_, o.id_i, o.id_j, o.min_distance, sigma_));
      }
      if (ctr_.collisions >= marks_.collisions() && on_collision_mark(s, reason)) return {reason};
      if (ctr_.events >= stop.events) return {StopReason::events};
    }
  }

  // The marks for the current stop condition and the thermostat's next global action.
  void refresh_marks() {
    double action = never;
    if constexpr (Thermostat::has_global_actions) action = thermo_.next_global_time();
    marks_.refresh(n_, action);
  }

  // --- collisions ----------------------------------------------------------------------------------
  // Called when collapse_.on_collision() reports too many collisions at one instant.
  [[noreturn]] void throw_instant_collapse(std::uint32_t id_i, std::uint32_t id_j) const {
    throw InelasticCollapse(collapse_.instant(now_, id_i, id_j));
  }
  // Counts the collision of i and j at now_ (r = x_i - x_j at contact, r2 = |r|^2) and reports it
  // to the observers that want collisions; id_of(k) is particle k's identity.
  template <class IdOf>
  void record_collision(std::uint32_t i, std::uint32_t j, const Vec<D>& r, double r2, const CollisionOutcome<D>& c,
                        IdOf&& id_of) {
    ++ctr_.collisions;
    ctr_.virial -= mass_ * c.f * r2;
    ctr_.energy_loss += c.loss;
    if (marks_.observes_collisions()) {
      CollisionEvent<D> event{now_, i, j, id_of(i), id_of(j), r, {}, c.restitution, c.loss};
      for (int k = 0; k < D; ++k) event.impulse[k] = -mass_ * c.f * r[k];
      if constexpr (ContactRule<Rule, D>)
        for (int k = 0; k < D; ++k) event.impulse[k] += mass_ * c.tangential[k];
      marks_.notify(event);
    }
  }

  // --- clock -----------------------------------------------------------------------------------------
  // The frame's part of reset_clock(): t, tau and the counters restart from 0 (the scheme shifts
  // its stored times by -t first).
  void reset_frame_clock() {
    rule_.shift_time(now_);
    thermo_.shift_time(now_);
    now_ = 0.0;
    ctr_ = Counters{};
    collapse_.reset(0.0);
  }
  void configure_collapse() {
    collapse_.block = options_.collapse_block;
    collapse_.ratio = options_.collapse_ratio;
    collapse_.reset(now_);
  }

  // --- checkpoint header -----------------------------------------------------------------------------
  void save_frame(StateArrays& s) const {
    s.put_scalar("engine/dimension", std::int64_t{D});
    s.put_scalar("engine/N", static_cast<std::uint64_t>(n_));
    s.put("engine/box", std::vector<double>(box_.edge.begin(), box_.edge.end()));
    s.put_scalar("engine/sigma", sigma_);
    s.put_scalar("engine/mass", mass_);
    s.put_scalar("engine/time", now_);
    s.put_scalar("engine/total_events", total_events_);
    s.put("engine/collapse", collapse_.saved());
    save_counters(s, "engine", ctr_);
  }
  // The system, before the scheme allocates its structures.
  void load_frame_system(const StateArrays& s) {
    if (s.scalar<std::int64_t>("engine/dimension") != D)
      throw std::runtime_error("checkpoint: engine/dimension does not match this engine");
    n_ = static_cast<std::size_t>(s.scalar<std::uint64_t>("engine/N"));
    const auto& boxv = s.get<double>("engine/box", D);
    for (int k = 0; k < D; ++k) box_.edge[k] = boxv[k];
    sigma_ = s.scalar<double>("engine/sigma");
    sigma2_ = sigma_ * sigma_;
    mass_ = s.scalar<double>("engine/mass");
  }
  // The clock, the counters and the collapse detector, after the scheme has allocated.
  void load_frame_clock(const StateArrays& s) {
    now_ = s.scalar<double>("engine/time");
    total_events_ = s.scalar<std::uint64_t>("engine/total_events");
    collapse_.restore(s.get<double>("engine/collapse", 6));
    ctr_ = load_counters(s, "engine");
  }

  Box<D> box_{};
  double sigma_ = 1.0, sigma2_ = 1.0, mass_ = 1.0;
  std::size_t n_ = 0;
  Rule rule_;
  Thermostat thermo_;
  EngineOptions options_;

  double now_ = 0.0;
  Counters ctr_;
  std::uint64_t total_events_ = 0;  // never reset
  std::uint64_t next_overlap_check_ = 0;
  CollapseDetector collapse_;
  MarkSchedule<D> marks_;

 private:
  // Samples the observers whose tau mark is reached; true when the run must stop.
  template <class Scheme>
  bool on_collision_mark(Scheme& s, StopReason& reason) {
    if (marks_.sample_at_collisions(
            ctr_.collisions, n_, [&] { return s.view_at(now_); }, reason))
      return true;
    refresh_marks();
    return false;
  }
  // Order at one instant: particle events (already done), thermostat action, samples, stop.
  template <class Scheme>
  bool on_time_mark(Scheme& s, double t, StopReason& reason) {
    t = std::max(t, now_);
    now_ = t;
    if constexpr (Thermostat::has_global_actions) {
      if (thermo_.next_global_time() <= t) s.global_action(t);
    }
    if (marks_.sample_at_time(
            t, [&] { return s.view_at(t); }, reason))
      return true;
    refresh_marks();
    return false;
  }
};

}  // namespace haff::md
