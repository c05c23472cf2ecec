#pragma once
// Minimal white-noise thermostats for the DSMC tests, written against the thermostat interface of
// md/thermostats/none.hpp. They stand in for the real md/thermostats/white_noise*.hpp until those
// exist; the DSMC code paths they drive (global actions at t = k dt with centre-of-mass removal,
// per-particle Poisson events) are the ones the real thermostats use.
//
// Kick: v += sqrt(A dt) xi, xi with independent components of variance s^2 (uniform on
// [-1/2, 1/2]: s^2 = 1/12, or Gaussian of the same variance) [Williams & MacKintosh, Phys. Rev. E
// 54, R9 (1996)]. Random numbers: Philox keyed on the seed, counting on (particle, kick index,
// realisation, purpose), as md/random.hpp prescribes.

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "md/random.hpp"
#include "md/state_arrays.hpp"
#include "md/vec.hpp"

namespace haff::md::dsmc::testing {

enum class Noise { uniform, gaussian };

// Components of xi from one Philox block (D <= 3 components, 4 words).
template <int D>
inline Vec<D> noise_vector(std::uint64_t seed, std::uint32_t realisation, StreamPurpose purpose, std::uint32_t id,
                           std::uint32_t index, Noise noise) {
  const auto w = philox_block(seed, realisation, purpose, id, index);
  Vec<D> xi{};
  if (noise == Noise::uniform) {
    for (int k = 0; k < D; ++k) xi[k] = uniform_centered32(w[k]);
  } else {
    // Box-Muller on pairs of words, scaled to variance 1/12.
    const double s = std::sqrt(1.0 / 12.0);
    const double r1 = std::sqrt(-2.0 * std::log(uniform_open32(w[0])));
    const double a1 = 2.0 * std::numbers::pi * uniform_open32(w[1]);
    xi[0] = s * r1 * std::cos(a1);
    xi[1] = s * r1 * std::sin(a1);
    if constexpr (D == 3) {
      const double r2 = std::sqrt(-2.0 * std::log(uniform_open32(w[2])));
      xi[2] = s * r2 * std::cos(2.0 * std::numbers::pi * uniform_open32(w[3]));
    }
  }
  return xi;
}

// Every particle kicked at t = t_start + k dt, then the centre-of-mass velocity removed.
template <int D>
struct GlobalKicks {
  static constexpr const char* name = "test_global_kicks";
  static constexpr bool has_global_actions = true;
  static constexpr bool has_particle_events = false;
  static constexpr bool global_action_changes_all = true;

  double A = 1e-3, dt = 1.0;
  Noise noise = Noise::uniform;
  std::uint64_t seed = 1;
  std::uint32_t realisation = 0;
  bool record_times = false;

  double next = std::numeric_limits<double>::infinity();
  std::uint32_t index = 0;
  double amplitude = 0.0;
  std::vector<double> times;  // of the global actions, when record_times

  [[nodiscard]] double next_global_time() const { return next; }
  void begin_global(double t) {
    amplitude = std::sqrt(A * dt);
    if (record_times) times.push_back(t);
  }
  void kick(std::uint32_t id, Vec<D>& v) const {
    const Vec<D> xi = noise_vector<D>(seed, realisation, StreamPurpose::thermostat_kick, id, index, noise);
    for (int k = 0; k < D; ++k) v[k] += amplitude * xi[k];
  }
  [[nodiscard]] bool removes_centre_of_mass() const { return true; }
  void end_global() {
    ++index;
    next = start_time + dt * static_cast<double>(index + 1);  // t = t_start + k dt without accumulating round-off
  }
  [[nodiscard]] double particle_time(std::uint32_t) const { return std::numeric_limits<double>::infinity(); }
  void particle_kick(std::uint32_t, std::uint32_t, Vec<D>&, double) {}

  double start_time = 0.0;
  void start(double t, const std::vector<std::uint32_t>&) {
    start_time = t;
    index = 0;
    next = t + dt;
  }
  void stop() { next = std::numeric_limits<double>::infinity(); }
  void shift_time(double t0) {
    start_time -= t0;
    next -= t0;
    for (auto& t : times) t -= t0;
  }
  void permute(const std::vector<std::uint32_t>&) {}
  void save(StateArrays& s) const {
    s.put("thermostat/test_global", std::vector<double>{next, start_time, double(index)});
  }
  void load(const StateArrays& s, std::size_t) {
    const auto& x = s.get<double>("thermostat/test_global", 3);
    next = x[0];
    start_time = x[1];
    index = static_cast<std::uint32_t>(x[2]);
  }
};

// Each particle kicked at its own Poisson times of rate 1/dt (same energy input per unit time as
// GlobalKicks without the centre-of-mass removal), no global action.
template <int D>
struct PoissonKicks {
  static constexpr const char* name = "test_poisson_kicks";
  static constexpr bool has_global_actions = false;
  static constexpr bool has_particle_events = true;
  static constexpr bool global_action_changes_all = false;

  double A = 1e-3, dt = 1.0;
  Noise noise = Noise::uniform;
  std::uint64_t seed = 1;
  std::uint32_t realisation = 0;

  std::vector<double> when;          // next kick time of each particle
  std::vector<std::uint32_t> count;  // kicks so far of each particle
  std::vector<double> kick_times;    // all kick times, in processing order (for tests)
  bool record_times = false;

  [[nodiscard]] double next_global_time() const { return std::numeric_limits<double>::infinity(); }
  void begin_global(double) {}
  void kick(std::uint32_t, Vec<D>&) const {}
  [[nodiscard]] bool removes_centre_of_mass() const { return false; }
  void end_global() {}
  [[nodiscard]] double particle_time(std::uint32_t i) const { return when[i]; }
  void particle_kick(std::uint32_t i, std::uint32_t id, Vec<D>& v, double t) {
    const Vec<D> xi = noise_vector<D>(seed, realisation, StreamPurpose::thermostat_kick, id, count[i], noise);
    const double a = std::sqrt(A * dt);
    for (int k = 0; k < D; ++k) v[k] += a * xi[k];
    if (record_times) kick_times.push_back(t);
    ++count[i];
    when[i] = t + waiting_time(id, count[i]);
  }
  [[nodiscard]] double waiting_time(std::uint32_t id, std::uint32_t k) const {
    const auto w = philox_block(seed, realisation, StreamPurpose::thermostat_poisson, id, k);
    return -dt * std::log(uniform_open32(w[0]));
  }

  void start(double t, const std::vector<std::uint32_t>& ids) {
    when.resize(ids.size());
    count.assign(ids.size(), 0);
    for (std::size_t i = 0; i < ids.size(); ++i) when[i] = t + waiting_time(ids[i], 0);
  }
  void stop() { when.assign(when.size(), std::numeric_limits<double>::infinity()); }
  void shift_time(double t0) {
    for (auto& t : when) t -= t0;
  }
  void permute(const std::vector<std::uint32_t>&) {}
  void save(StateArrays& s) const {
    s.put("thermostat/test_poisson_when", when);
    s.put("thermostat/test_poisson_count", std::vector<std::uint64_t>(count.begin(), count.end()));
  }
  void load(const StateArrays& s, std::size_t n) {
    when = s.get<double>("thermostat/test_poisson_when", n);
    const auto& c = s.get<std::uint64_t>("thermostat/test_poisson_count", n);
    count.assign(c.begin(), c.end());
  }
};

}  // namespace haff::md::dsmc::testing
