#pragma once
// When a run stops. Values are absolute on the current clock (tau, t and counts since the last
// reset); a run stops at the first condition met, exactly: right after the collision that makes
// tau (or the collision count) reach its target, or at time t after every event with time <= t.

#include <cstdint>
#include <limits>

namespace haff::md {

struct StopCondition {
  double tau = std::numeric_limits<double>::infinity();
  double time = std::numeric_limits<double>::infinity();
  std::uint64_t collisions = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t events = std::numeric_limits<std::uint64_t>::max();

  static StopCondition at_tau(double tau) { return StopCondition{.tau = tau}; }
  static StopCondition at_time(double t) { return StopCondition{.time = t}; }
  static StopCondition at_collisions(std::uint64_t c) { return StopCondition{.collisions = c}; }
};

enum class StopReason { tau, time, collisions, events, no_more_events };

// What run(stop) of every solver returns.
struct RunResult {
  StopReason reason;
};

[[nodiscard]] inline const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::tau:
      return "tau";
    case StopReason::time:
      return "time";
    case StopReason::collisions:
      return "collisions";
    case StopReason::events:
      return "events";
    case StopReason::no_more_events:
      return "no_more_events";
  }
  return "?";
}

}  // namespace haff::md
