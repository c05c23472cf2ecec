#pragma once
// Running totals of a run, reset with the clock at the start of production.

#include <cstdint>
#include <string>
#include <vector>

#include "md/common/state_arrays.hpp"

namespace haff::md {

struct Counters {
  std::uint64_t collisions = 0;          // velocity-changing pair collisions (tau = 2 collisions / N)
  std::uint64_t events = 0;              // every particle event popped from the calendar
  std::uint64_t crossings = 0;           // cell crossings
  std::uint64_t invalid_collisions = 0;  // predictions voided because the partner had changed
  std::uint64_t grazing = 0;             // contacts with zero normal velocity after round-off (no impulse)
  std::uint64_t global_actions = 0;      // thermostat actions on all particles (kicks at t = k dt)
  std::uint64_t particle_kicks = 0;      // thermostat actions on one particle (Poisson kicks)
  std::uint64_t reorders = 0;            // particle arrays sorted by cell for locality
  // Collisional virial: sum over collisions of J_i . (x_i - x_j) at contact, J_i = impulse on i.
  // The excess pressure is p - nT = virial / (d V t) over an interval t [Allen & Tildesley, sec. 2.4].
  double virial = 0.0;
  double energy_loss = 0.0;  // kinetic energy removed by inelastic collisions
};

// Checkpoint entries `<prefix>/counters/u64` and `<prefix>/counters/f64` (EDMD: "engine", DSMC:
// "dsmc"); the column order is part of the checkpoint format.
inline void save_counters(StateArrays& s, const std::string& prefix, const Counters& c) {
  s.put(prefix + "/counters/u64",
        std::vector<std::uint64_t>{c.collisions, c.events, c.crossings, c.invalid_collisions, c.grazing,
                                   c.global_actions, c.particle_kicks, c.reorders});
  s.put(prefix + "/counters/f64", std::vector<double>{c.virial, c.energy_loss});
}
[[nodiscard]] inline Counters load_counters(const StateArrays& s, const std::string& prefix) {
  const auto& u = s.get<std::uint64_t>(prefix + "/counters/u64", 8);
  const auto& f = s.get<double>(prefix + "/counters/f64", 2);
  return Counters{u[0], u[1], u[2], u[3], u[4], u[5], u[6], u[7], f[0], f[1]};
}

}  // namespace haff::md
