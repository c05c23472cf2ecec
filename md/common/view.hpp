#pragma once
// Read-only view of the engine's state for observers, valid during the call that receives it.
// Positions are brought up to the view's time on the fly (x + v (t - t_local)) without writing
// anything back, so observing never changes the trajectory, not even in the last bit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/box.hpp"
#include "md/common/counters.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// Where a view finds each particle's data: strided arrays, so that a view reads the engine's
// 128-byte particle blocks (md/edmd/particles.hpp, block_arrays) and DSMC's 32-byte velocity records in place, without
// a copy.
template <int D>
struct ParticleArrays {
  const std::byte* v = nullptr;  // Vec<D>: current velocity
  std::size_t v_stride = 0;
  const std::byte* x = nullptr;  // Vec<D>: position at the local time, folded; null: all at the origin
  std::size_t x_stride = 0;
  const std::byte* t = nullptr;  // double: local time of x; null: x is at the view's time
  std::size_t t_stride = 0;
  const std::byte* id = nullptr;  // std::uint32_t: identity; null: memory order is identity order
  std::size_t id_stride = 0;
  const std::array<std::int32_t, D>* image = nullptr;  // periodic images crossed; null: none

  // Velocities only (positions not tracked), in identity order, `stride` bytes apart.
  static ParticleArrays velocities(const Vec<D>* first, std::size_t stride) {
    ParticleArrays a;
    a.v = reinterpret_cast<const std::byte*>(first);
    a.v_stride = stride;
    return a;
  }
};

// Spins of rough particles (md/rules/rough_spheres.hpp) in memory order: `components` values per
// particle (3 in 3D, 1 in 2D), each the surface speed w = sigma omega / 2 of the angular velocity
// omega; moment of inertia I = q m sigma^2 / 4, so a particle's rotational energy is q m |w|^2 / 2.
// Null for smooth particles.
struct SpinArray {
  const double* w = nullptr;
  int components = 0;
  double inertia_q = 0.0;
};

// A mixture's species (md/dsmc/simulation.hpp): the species of each particle in memory order and
// the mass of each species. Null for one species (every particle of View::mass()).
struct SpeciesArray {
  const std::uint8_t* of = nullptr;
  const double* mass = nullptr;
  std::size_t count = 0;
};

template <int D>
class View {
 public:
  View(const ParticleArrays<D>& arrays, std::size_t n, const Box<D>& box, double sigma, double mass, double time,
       const Counters& counters)
      : a_(arrays), n_(n), box_(box), sigma_(sigma), mass_(mass), t_(time), c_(counters) {}

  static constexpr int dimension = D;
  [[nodiscard]] std::size_t size() const { return n_; }
  [[nodiscard]] double time() const { return t_; }
  // tau = 2 collisions / N, the mean number of collisions per particle since the last reset.
  [[nodiscard]] double tau() const { return 2.0 * static_cast<double>(c_.collisions) / static_cast<double>(n_); }
  [[nodiscard]] const Counters& counters() const { return c_; }
  [[nodiscard]] const Box<D>& box() const { return box_; }
  [[nodiscard]] double sigma() const { return sigma_; }
  // The particle mass; with species, the mean mass sum_i m_i / N (mass(i) is particle i's).
  [[nodiscard]] double mass() const { return mass_; }

  // Species (a mixture): species(i) in 0 .. species_count() - 1, with one species 0 for all.
  void set_species(const SpeciesArray& s) { species_ = s; }
  [[nodiscard]] bool has_species() const { return species_.of != nullptr; }
  [[nodiscard]] std::size_t species_count() const { return has_species() ? species_.count : 1; }
  [[nodiscard]] std::size_t species(std::size_t i) const { return has_species() ? species_.of[i] : 0; }
  [[nodiscard]] double species_mass(std::size_t s) const { return has_species() ? species_.mass[s] : mass_; }
  [[nodiscard]] double mass(std::size_t i) const { return has_species() ? species_.mass[species_.of[i]] : mass_; }

  // Particle i in memory order (which the engine permutes for locality); id(i) is its stable
  // identity 0..N-1 from the initial state. Observers that follow particles key on id.
  [[nodiscard]] std::uint32_t id(std::size_t i) const {
    return a_.id == nullptr ? static_cast<std::uint32_t>(i) : at<std::uint32_t>(a_.id, a_.id_stride, i);
  }
  [[nodiscard]] const Vec<D>& velocity(std::size_t i) const { return at<Vec<D>>(a_.v, a_.v_stride, i); }
  // Position at time(), folded into [0, L).
  [[nodiscard]] Vec<D> position(std::size_t i) const {
    const Vec<D> u = unfolded(i);
    Vec<D> x;
    for (int k = 0; k < D; ++k) x[k] = box_.wrap(u[k], k);
    return x;
  }
  // Position at time() without periodic folding (for displacements).
  [[nodiscard]] Vec<D> unwrapped_position(std::size_t i) const {
    Vec<D> x = unfolded(i);
    if (a_.image != nullptr)
      for (int k = 0; k < D; ++k) x[k] += static_cast<double>(a_.image[i][k]) * box_.edge[k];
    return x;
  }

  // Sum of m v^2 / 2 and the total momentum (lab frame), in memory order.
  [[nodiscard]] double kinetic_energy() const {
    double s = 0.0;
    if (has_species()) {
      for (std::size_t i = 0; i < n_; ++i) s += mass(i) * norm2<D>(velocity(i));
      return 0.5 * s;
    }
    for (std::size_t i = 0; i < n_; ++i) s += norm2<D>(velocity(i));
    return 0.5 * mass_ * s;
  }
  [[nodiscard]] Vec<D> momentum() const {
    Vec<D> P{};
    if (has_species()) {
      for (std::size_t i = 0; i < n_; ++i)
        for (int k = 0; k < D; ++k) P[k] += mass(i) * velocity(i)[k];
      return P;
    }
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) P[k] += velocity(i)[k];
    for (int k = 0; k < D; ++k) P[k] *= mass_;
    return P;
  }
  // Granular temperature T = m <|v - V|^2> / d in the centre-of-mass frame (V the mean velocity);
  // with species sum_i m_i |v_i - u|^2 / (d N), u the mass-averaged velocity: the mixture's
  // sum_s x_s T_s.
  [[nodiscard]] double temperature() const {
    const Vec<D> P = momentum();
    const double mv2 = 2.0 * kinetic_energy() - norm2<D>(P) / (mass_ * static_cast<double>(n_));
    return mv2 / (D * static_cast<double>(n_));
  }
  // Spins (rough particles only): w of particle i (memory order), SpinArray::components values.
  void set_spins(const SpinArray& spins) { spins_ = spins; }
  [[nodiscard]] bool has_spins() const { return spins_.w != nullptr; }
  [[nodiscard]] const SpinArray& spins() const { return spins_; }
  [[nodiscard]] const double* spin(std::size_t i) const {
    return spins_.w + i * static_cast<std::size_t>(spins_.components);
  }
  // Rotational temperature T_rot = I <|omega|^2> / d_rot = q m <|w|^2> / d_rot (d_rot = 3 in 3D, 1
  // in 2D); NaN without spins.
  [[nodiscard]] double rotational_temperature() const {
    if (!has_spins()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0.0;
    const std::size_t m = n_ * static_cast<std::size_t>(spins_.components);
    for (std::size_t k = 0; k < m; ++k) s += spins_.w[k] * spins_.w[k];
    return spins_.inertia_q * mass_ * s / (static_cast<double>(spins_.components) * static_cast<double>(n_));
  }
  // Velocities in identity order, row-major N x D.
  [[nodiscard]] std::vector<double> velocities_by_id() const {
    std::vector<double> out(n_ * D);
    for (std::size_t i = 0; i < n_; ++i)
      for (int k = 0; k < D; ++k) out[D * id(i) + k] = velocity(i)[k];
    return out;
  }
  // Positions (folded) in identity order, row-major N x D.
  [[nodiscard]] std::vector<double> positions_by_id() const {
    std::vector<double> out(n_ * D);
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec<D> x = position(i);
      for (int k = 0; k < D; ++k) out[D * id(i) + k] = x[k];
    }
    return out;
  }

 private:
  template <class T>
  [[nodiscard]] static const T& at(const std::byte* base, std::size_t stride, std::size_t i) {
    return *reinterpret_cast<const T*>(base + i * stride);
  }
  // Position at time() before folding: the stored position moved on by v (time() - local time).
  [[nodiscard]] Vec<D> unfolded(std::size_t i) const {
    if (a_.x == nullptr) return Vec<D>{};
    Vec<D> x = at<Vec<D>>(a_.x, a_.x_stride, i);
    if (a_.t != nullptr) {
      const double dt = t_ - at<double>(a_.t, a_.t_stride, i);
      const Vec<D>& v = velocity(i);
      for (int k = 0; k < D; ++k) x[k] += v[k] * dt;
    }
    return x;
  }

  ParticleArrays<D> a_;
  std::size_t n_;
  Box<D> box_;
  double sigma_, mass_, t_;
  const Counters& c_;
  SpinArray spins_{};
  SpeciesArray species_{};
};

}  // namespace haff::md
