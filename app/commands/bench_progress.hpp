#pragma once
// Progress of `haff bench` on stderr, as `haff run` shows its own: a benchmark's engine runs to
// its target tau in steps of 1/200 of the way, and after a step a line
//   haff bench thermostat: heated, timed: tau 3.10 of 6 (52%), 41 s
// is printed when two seconds have passed since the last one (nothing for a shorter benchmark).
// Stepping does not change the trajectory: the engine stops after the collision that reaches a
// step's tau and continues from there. Two hundred stops cost nothing measurable next to the
// events between them.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "md/common/stop.hpp"

namespace haff::app {

class BenchProgress {
 public:
  explicit BenchProgress(std::string command) : command_(std::move(command)) {}

  // Runs `engine` (of N particles) until tau = tau_end, reporting under `phase`.
  template <class Engine>
  void run_to_tau(Engine& engine, std::size_t N, double tau_end, std::string_view phase) {
    const auto tau = [&] { return 2.0 * static_cast<double>(engine.counters().collisions) / static_cast<double>(N); };
    const double start = tau(), step = std::max(tau_end - start, 0.0) / 200.0;
    while (true) {
      const double target = std::min(tau_end, tau() + step);
      const auto result = engine.run(md::StopCondition::at_tau(target));
      if (target >= tau_end || result.reason != md::StopReason::tau) break;
      report(phase, tau(), tau_end);
    }
  }

 private:
  void report(std::string_view phase, double tau, double tau_end) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(2)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    std::cerr << fmt::format("haff bench {}: {}: tau {:.3g} of {:g} ({:.0f}%), {:.0f} s\n", command_, phase, tau,
                             tau_end, 100.0 * tau / tau_end, elapsed);
  }

  std::string command_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now(), last_ = started_;
};

}  // namespace haff::app
