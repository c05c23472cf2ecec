#pragma once
// Observers: measurements the engine calls at the sample points they request. They see a
// read-only View and can never change the dynamics. Adding one touches no engine code: derive
// from Observer<D>, register it with Engine::add_observer (the engine does not own it).
//
// Sample points (docs/engine.md, "Observers"):
//  - in tau: the engine calls sample() right after the collision that makes tau = 2 C / N reach
//    the requested value (C the collision count since the last reset), i.e. at the smallest C with
//    2 C / N >= tau_requested; view.tau() is the exact 2 C / N, view.time() that collision's time;
//  - in t: the engine calls sample() at exactly t, after every event with time <= t (including a
//    thermostat action at t), with positions brought up to t.
// After sample() the engine asks again for the next points; they must lie strictly later.
//
// Per-collision data (for the collisional pressure, for instance) comes through on_collision(),
// called only for observers whose wants_collisions() returns true; the engine also accumulates the
// virial and the energy loss in View::counters() for free.

#include <concepts>
#include <cstdint>
#include <limits>

#include "md/common/enumerations.hpp"
#include "md/common/vec.hpp"
#include "md/common/view.hpp"

namespace haff::md {

template <int D>
struct CollisionEvent {
  double t;                  // time of contact
  std::uint32_t i, j;        // memory indices (valid during the call)
  std::uint32_t id_i, id_j;  // stable identities
  Vec<D> separation;         // x_i - x_j at contact (minimum image), |separation| = sigma
  Vec<D> impulse;            // momentum given to i (j receives -impulse)
  double restitution;        // the r applied
  double energy_loss;        // kinetic energy removed
};

template <int D>
class Observer {
 public:
  virtual ~Observer() = default;
  // Next requested sample point on each clock; infinity when none.
  [[nodiscard]] virtual double next_tau() const { return std::numeric_limits<double>::infinity(); }
  [[nodiscard]] virtual double next_time() const { return std::numeric_limits<double>::infinity(); }
  // Called at the requested point; `clock` says which request was reached.
  virtual void sample(const View<D>& view, Clock clock) = 0;
  [[nodiscard]] virtual bool wants_collisions() const { return false; }
  virtual void on_collision(const CollisionEvent<D>&) {}
};

// What both solvers require of what they call at sample points: the protocol of Observer<D>.
// Every observer derives from Observer<D>; the concept states the protocol once for the solvers'
// and the contract tests' static checks.
template <class O, int D>
concept ObserverFor = requires(O& o, const O& co, const View<D>& view, const CollisionEvent<D>& event) {
  { co.next_tau() } -> std::convertible_to<double>;
  { co.next_time() } -> std::convertible_to<double>;
  o.sample(view, Clock::tau);
  { co.wants_collisions() } -> std::convertible_to<bool>;
  o.on_collision(event);
};

static_assert(ObserverFor<Observer<2>, 2> && ObserverFor<Observer<3>, 3>);

}  // namespace haff::md
