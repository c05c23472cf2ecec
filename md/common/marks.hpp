#pragma once
// Marks of a run loop: the points at which a simulation leaves its event loop to do something
// other than the next event. They are the stop condition (md/common/stop.hpp), the observers' next
// requested samples (in tau, counted as collisions, or in t) and the thermostat's next global
// action. Every solver keeps them in a MarkSchedule (below): both event-driven schemes through
// their frame (md/edmd/frame.hpp) and the DSMC simulation (md/dsmc/), so that all sample and stop
// at the same points by the same rules.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "md/common/observer.hpp"
#include "md/common/stop.hpp"

namespace haff::md {

struct RunMarks {
  static constexpr std::uint64_t no_collision_mark = std::numeric_limits<std::uint64_t>::max();
  double time = std::numeric_limits<double>::infinity();
  std::uint64_t collisions = no_collision_mark;
};

// The smallest collision count C with 2 C / N >= tau as View::tau() computes it, exactly in
// floating point (a plain ceil(tau N / 2) can be one off), so a sample requested at tau sees
// tau() >= tau. `max` for tau = infinity, 0 for tau <= 0.
[[nodiscard]] inline std::uint64_t collisions_for_tau(double tau, std::size_t particles) {
  if (!(tau < std::numeric_limits<double>::infinity())) return RunMarks::no_collision_mark;
  if (!(tau > 0.0)) return 0;
  const double n = static_cast<double>(particles);
  auto c = static_cast<std::uint64_t>(std::ceil(tau * n / 2.0));
  while (c > 0 && 2.0 * static_cast<double>(c - 1) / n >= tau) --c;
  while (2.0 * static_cast<double>(c) / n < tau) ++c;
  return c;
}

// The next marks: the earliest of the stop condition, the observers' next samples and
// `action_time` (the thermostat's next global action, or another solver-specific time).
template <int D>
[[nodiscard]] RunMarks next_marks(const StopCondition& stop, const std::vector<Observer<D>*>& observers,
                                  std::size_t particles, double action_time) {
  RunMarks m{std::min(stop.time, action_time), std::min(stop.collisions, collisions_for_tau(stop.tau, particles))};
  for (const auto* o : observers) {
    m.time = std::min(m.time, o->next_time());
    m.collisions = std::min(m.collisions, collisions_for_tau(o->next_tau(), particles));
  }
  return m;
}

// An observer must move its schedule past a sample it has taken, or the run loop would sample it
// again at once forever.
inline void check_sample_advanced(double before, double after) {
  if (!(after > before)) throw std::logic_error("observer did not advance its sample schedule after sample()");
}

// Samples, in order, every observer whose next tau has been reached at `collisions`;
// view_at() makes the view (once per sample: observers may share a cached one).
template <int D, class ViewAt>
void sample_tau_marks(const std::vector<Observer<D>*>& observers, std::uint64_t collisions, std::size_t particles,
                      ViewAt&& view_at) {
  for (auto* o : observers)
    for (;;) {
      const double requested = o->next_tau();
      if (collisions_for_tau(requested, particles) > collisions) break;
      o->sample(view_at(), Clock::tau);
      check_sample_advanced(requested, o->next_tau());
    }
}

// Samples every observer whose next t is at or before t.
template <int D, class ViewAt>
void sample_time_marks(const std::vector<Observer<D>*>& observers, double t, ViewAt&& view_at) {
  for (auto* o : observers)
    for (;;) {
      const double requested = o->next_time();
      if (!(requested <= t)) break;
      o->sample(view_at(), Clock::time);
      check_sample_advanced(requested, o->next_time());
    }
}

// Whether the collision count ends the run (tau first, as it is the usual target), and why.
[[nodiscard]] inline bool stops_at_collisions(const StopCondition& stop, std::uint64_t collisions,
                                              std::size_t particles, StopReason& reason) {
  if (collisions >= collisions_for_tau(stop.tau, particles)) {
    reason = StopReason::tau;
    return true;
  }
  if (collisions >= stop.collisions) {
    reason = StopReason::collisions;
    return true;
  }
  return false;
}

// What a run loop keeps besides its own state: the observers, the stop condition of the current
// run and its next marks.
template <int D>
class MarkSchedule {
 public:
  void add_observer(Observer<D>& o) {
    observers_.push_back(&o);
    if (o.wants_collisions()) collision_observers_.push_back(&o);
  }
  void clear_observers() {
    observers_.clear();
    collision_observers_.clear();
  }
  [[nodiscard]] bool observes_collisions() const { return !collision_observers_.empty(); }
  void notify(const CollisionEvent<D>& c) const {
    for (auto* o : collision_observers_) o->on_collision(c);
  }

  void start(const StopCondition& stop) { stop_ = stop; }
  [[nodiscard]] const StopCondition& stop() const { return stop_; }
  // The next marks; `action_time` as in next_marks().
  void refresh(std::size_t particles, double action_time) {
    next_ = next_marks(stop_, observers_, particles, action_time);
  }
  [[nodiscard]] double time() const { return next_.time; }
  [[nodiscard]] std::uint64_t collisions() const { return next_.collisions; }

  // At a collision mark: samples every observer whose tau is reached; true when the run stops
  // there (reason set). The caller refreshes the marks when it goes on.
  template <class ViewAt>
  [[nodiscard]] bool sample_at_collisions(std::uint64_t collisions, std::size_t particles, ViewAt&& view_at,
                                          StopReason& reason) {
    sample_tau_marks(observers_, collisions, particles, view_at);
    return stops_at_collisions(stop_, collisions, particles, reason);
  }
  // At time t, after every event and action with time <= t: samples every observer whose time is
  // reached; true when the run stops at t (reason set).
  template <class ViewAt>
  [[nodiscard]] bool sample_at_time(double t, ViewAt&& view_at, StopReason& reason) {
    sample_time_marks(observers_, t, view_at);
    if (stop_.time <= t) {
      reason = StopReason::time;
      return true;
    }
    return false;
  }

 private:
  std::vector<Observer<D>*> observers_;
  std::vector<Observer<D>*> collision_observers_;
  StopCondition stop_{};
  RunMarks next_{};
};

}  // namespace haff::md
