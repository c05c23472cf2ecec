#pragma once
// Read-only view of the engine's state for observers, valid during the call that receives it.
// Positions are brought up to the view's time on the fly (x + v (t - t_local)) without writing
// anything back, so observing never changes the trajectory, not even in the last bit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/box.hpp"
#include "md/counters.hpp"
#include "md/particles.hpp"
#include "md/vec.hpp"

namespace haff::md {

template <int D>
class View {
 public:
  View(const ParticleBlock<D>* blocks, const std::array<std::int32_t, D>* images, std::size_t n, const Box<D>& box,
       double sigma, double mass, double time, const Counters& counters)
      : b_(blocks), image_(images), n_(n), box_(box), sigma_(sigma), mass_(mass), t_(time), c_(counters) {}

  static constexpr int dimension = D;
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] double time() const { return t_; }
  // tau = 2 collisions / N, the mean number of collisions per particle since the last reset.
  [[nodiscard]] double tau() const { return 2.0 * static_cast<double>(c_.collisions) / static_cast<double>(n_); }
  [[nodiscard]] const Counters& counters() const { return c_; }
  [[nodiscard]] const Box<D>& box() const { return box_; }
  [[nodiscard]] double sigma() const { return sigma_; }
  [[nodiscard]] double mass() const { return mass_; }

  // Particle i in memory order (which the engine permutes for locality); id(i) is its stable
  // identity 0..N-1 from the initial state. Observers that follow particles key on id.
  [[nodiscard]] std::uint32_t id(std::size_t i) const { return b_[i].slot.id; }
  [[nodiscard]] const Vec<D>& velocity(std::size_t i) const { return b_[i].hot.v; }
  // Position at time(), folded into [0, L).
  [[nodiscard]] Vec<D> position(std::size_t i) const {
    Vec<D> x;
    const double dt = t_ - b_[i].hot.t;
    for (int k = 0; k < D; ++k) x[k] = box_.wrap(b_[i].hot.x[k] + b_[i].hot.v[k] * dt, k);
    return x;
  }
  // Position at time() without periodic folding (for displacements).
  [[nodiscard]] Vec<D> unwrapped_position(std::size_t i) const {
    Vec<D> x;
    const double dt = t_ - b_[i].hot.t;
    for (int k = 0; k < D; ++k)
      x[k] = b_[i].hot.x[k] + b_[i].hot.v[k] * dt + static_cast<double>(image_[i][k]) * box_.edge[k];
    return x;
  }

  // Sum of m v^2 / 2 and the total momentum (lab frame), in memory order.
  [[nodiscard]] double kinetic_energy() const {
    double s = 0.0;
    for (std::size_t i = 0; i < n_; ++i) s += norm2<D>(b_[i].hot.v);
    return 0.5 * mass_ * s;
  }
  [[nodiscard]] Vec<D> momentum() const {
    Vec<D> P{};
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) P[k] += b_[i].hot.v[k];
    for (int k = 0; k < D; ++k) P[k] *= mass_;
    return P;
  }
  // Granular temperature T = m <|v - V|^2> / d in the centre-of-mass frame (V the mean velocity).
  [[nodiscard]] double temperature() const {
    const Vec<D> P = momentum();
    const double mv2 = 2.0 * kinetic_energy() - norm2<D>(P) / (mass_ * static_cast<double>(n_));
    return mv2 / (D * static_cast<double>(n_));
  }
  // Velocities in identity order, row-major N x D.
  [[nodiscard]] std::vector<double> velocities_by_id() const {
    std::vector<double> out(n_ * D);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) out[D * b_[i].slot.id + k] = b_[i].hot.v[k];
    return out;
  }
  // Positions (folded) in identity order, row-major N x D.
  [[nodiscard]] std::vector<double> positions_by_id() const {
    std::vector<double> out(n_ * D);
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec<D> x = position(i);
      for (int k = 0; k < D; ++k) out[D * b_[i].slot.id + k] = x[k];
    }
    return out;
  }

 private:
  const ParticleBlock<D>* b_;
  const std::array<std::int32_t, D>* image_;
  std::size_t n_;
  Box<D> box_;
  double sigma_, mass_, t_;
  const Counters& c_;
};

}  // namespace haff::md
