#pragma once
// Detects inelastic collapse: infinitely many collisions in finite time [McNamara & Young, Phys.
// Fluids A 4, 496 (1992)]. In a collapse the collision times of a cluster converge geometrically
// until round-off freezes time; the cluster then keeps colliding at one instant until the
// velocities agree to the last bit, after which it moves as one overlapping body. Two signatures
// are watched:
//  - instant collisions: a collision in which both partners had their previous event no more than
//    1e-12 (|t| + t_event) earlier, t_event the mean time between two events of a particle. In a
//    healthy gas the chance of one is ~1e-12 per collision; a collapse produces dozens in a row.
//    More than `max_instant` of them is an error.
//  - pile-up: every `block` events the time they spanned is compared with the previous normal
//    block; a drop below `ratio` (or a block at a single instant) is an error. In a healthy gas
//    consecutive blocks agree to ~1/sqrt(block).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace haff::md {

class InelasticCollapse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CollapseDetector {
  std::uint32_t block = 4096;
  double ratio = 1e-9;
  std::uint32_t max_instant = 16;

  std::uint32_t in_block = 0;
  double block_start = 0.0;
  double reference = 0.0;       // span of the last normal block; 0 before the first
  double last_span = 0.0;       // span of the block that was just completed
  double event_interval = 0.0;  // mean time between two events of one particle
  std::uint64_t instant_collisions = 0;

  // True when the block that ends with the event at time t shows a pile-up.
  bool on_event(double t, std::size_t n_particles) {
    if (++in_block < block) return false;
    const double span = t - block_start;
    last_span = span;
    in_block = 0;
    block_start = t;
    if (!(span > 0.0) || (reference > 0.0 && span < ratio * reference)) return true;
    reference = span;
    event_interval = span * static_cast<double>(n_particles) / static_cast<double>(block);
    return false;
  }
  // True when too many collisions happened at one instant. since_i, since_j: time since each
  // partner's previous event.
  bool on_collision(double t, double since_i, double since_j) {
    if (std::max(since_i, since_j) <= 1e-12 * (std::abs(t) + event_interval)) ++instant_collisions;
    return instant_collisions > max_instant;
  }
  void reset(double t) {
    in_block = 0;
    block_start = t;
    reference = 0.0;
    instant_collisions = 0;
  }
};

}  // namespace haff::md
