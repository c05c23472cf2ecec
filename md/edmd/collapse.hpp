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
// The engines throw InelasticCollapse with what they saw; the run driver (md/run/realisation.cpp)
// adds the advice, which depends on the rule the run uses.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace haff::md {

class InelasticCollapse : public std::runtime_error {
 public:
  static constexpr std::uint32_t no_particle = std::numeric_limits<std::uint32_t>::max();
  enum class Signature { instant_collisions, pile_up };
  struct Details {
    Signature signature = Signature::instant_collisions;
    double time = 0.0;                     // when it was detected
    std::uint64_t instant_collisions = 0;  // collisions at a single instant so far
    std::uint32_t block = 0;               // pile-up: events per block
    double span = 0.0, reference = 0.0;    // pile-up: the time the last block spanned, and the block before
    std::uint32_t particle = no_particle, partner = no_particle;  // identities (no_particle: none)
  };

  explicit InelasticCollapse(const Details& d, const std::string& advice = {})
      : std::runtime_error(advice.empty() ? describe(d) : describe(d) + " " + advice), details_(d) {}
  [[nodiscard]] const Details& details() const { return details_; }
  // The same collapse, its message followed by `advice`.
  [[nodiscard]] InelasticCollapse with_advice(const std::string& advice) const {
    return InelasticCollapse(details_, advice);
  }

  [[nodiscard]] static std::string describe(const Details& d) {
    if (d.signature == Signature::instant_collisions)
      return fmt::format(
          "inelastic collapse at t = {}: {} collisions at a single instant (the last between particles "
          "{} and {}).",
          d.time, d.instant_collisions, d.particle, d.partner);
    return fmt::format(
        "inelastic collapse at t = {}: the last {} events spanned {} (the block before: {}); particle {} "
        "collides repeatedly{}.",
        d.time, d.block, d.span, d.reference, d.particle,
        d.partner == no_particle ? std::string() : fmt::format(" with particle {}", d.partner));
  }

 private:
  Details details_;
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

  // What the detector saw, for InelasticCollapse: after on_collision() returned true, the last
  // collision was between particles i and j (identities); after on_event(), particle i (and its
  // next partner, or no partner) had the event that ended the block.
  [[nodiscard]] InelasticCollapse::Details instant(double t, std::uint32_t i, std::uint32_t j) const {
    InelasticCollapse::Details d;
    d.signature = InelasticCollapse::Signature::instant_collisions;
    d.time = t;
    d.instant_collisions = instant_collisions;
    d.particle = i;
    d.partner = j;
    return d;
  }
  [[nodiscard]] InelasticCollapse::Details pile_up(double t, std::uint32_t i, std::uint32_t partner) const {
    InelasticCollapse::Details d;
    d.signature = InelasticCollapse::Signature::pile_up;
    d.time = t;
    d.instant_collisions = instant_collisions;
    d.block = block;
    d.span = last_span;
    d.reference = reference;
    d.particle = i;
    d.partner = partner;
    return d;
  }
  // Checkpoint entry <prefix>/collapse.
  [[nodiscard]] std::vector<double> saved() const {
    return {static_cast<double>(in_block),          block_start, reference, last_span, event_interval,
            static_cast<double>(instant_collisions)};
  }
  void restore(const std::vector<double>& c) {
    in_block = static_cast<std::uint32_t>(c[0]);
    block_start = c[1];
    reference = c[2];
    last_span = c[3];
    event_interval = c[4];
    instant_collisions = static_cast<std::uint64_t>(c[5]);
  }
};

}  // namespace haff::md
