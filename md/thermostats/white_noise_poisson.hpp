#pragma once
// White noise with independent Poisson kicks: each particle is kicked v += sqrt(A dt) xi at its
// own Poisson times of rate 1/dt, so every particle receives the same energy per unit time as
// under global kicks every dt (A/12 per component), with no global update. The total momentum
// then performs a random walk (kicks are not compensated); observers measure velocities in the
// centre-of-mass frame (View::temperature does), where the heating rate is (A/12)(1 - 1/N) as for
// global kicks with centre-of-mass removal.
//
// Random numbers: the n-th kick of the particle with identity id uses Philox blocks (seed,
// realisation, thermostat_kick | thermostat_poisson, id, n) for the increment and the next
// waiting time, independent of memory order; a restart continues from the saved per-particle
// kick counts and times.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/permute.hpp"
#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"
#include "md/thermostats/noise.hpp"
#include "md/thermostats/white_noise.hpp"

namespace haff::md {

template <int D>
class WhiteNoisePoisson {
 public:
  static constexpr const char* name = "white_noise_poisson";
  static constexpr std::array keys{noise_strength_key, kick_interval_key, noise_distribution_key};
  static constexpr bool has_global_actions = false;
  static constexpr bool has_particle_events = true;
  static constexpr bool global_action_changes_all = false;

  WhiteNoisePoisson() = default;
  explicit WhiteNoisePoisson(const WhiteNoiseParameters& p) : p_(p), amplitude_(std::sqrt(p.A * p.dt)) {
    p_.validate();
  }
  [[nodiscard]] const WhiteNoiseParameters& parameters() const { return p_; }

  [[nodiscard]] double next_global_time() const { return std::numeric_limits<double>::infinity(); }
  void begin_global(double) {}
  void kick(std::uint32_t, Vec<D>&) const {}
  [[nodiscard]] bool removes_centre_of_mass() const { return false; }
  void end_global() {}

  [[nodiscard]] double particle_time(std::uint32_t i) const {
    return running_ ? next_[i] : std::numeric_limits<double>::infinity();
  }
  void particle_kick(std::uint32_t i, std::uint32_t id, Vec<D>& v, double t) {
    const Vec<D> xi =
        white_noise_increment<D>(p_.noise, p_.seed, p_.realisation, StreamPurpose::thermostat_kick, id, count_[i]);
    for (int k = 0; k < D; ++k) v[k] += amplitude_ * xi[k];
    ++count_[i];
    next_[i] = t + waiting_time(id, count_[i]);
  }

  // Draws every particle's first kick time after t (continuing the per-particle streams).
  void start(double t, const std::vector<std::uint32_t>& ids) {
    if (count_.size() != ids.size()) {
      count_.assign(ids.size(), 0);
      next_.assign(ids.size(), 0.0);
    }
    for (std::size_t i = 0; i < ids.size(); ++i) next_[i] = t + waiting_time(ids[i], count_[i]);
    running_ = true;
  }
  void stop() { running_ = false; }
  void shift_time(double t0) {
    for (double& t : next_) t -= t0;
  }
  void permute(const std::vector<std::uint32_t>& new_to_old) {
    if (count_.empty()) return;
    permute_in_place(count_, new_to_old);
    permute_in_place(next_, new_to_old);
  }
  void save(StateArrays& s) const {
    s.put("thermostat/white_noise_poisson",
          std::vector<double>{p_.A, p_.dt, static_cast<double>(p_.noise), running_ ? 1.0 : 0.0});
    s.put("thermostat/white_noise_poisson_seed", std::vector<std::uint64_t>{p_.seed, p_.realisation});
    s.put("thermostat/kick_count", std::vector<std::uint64_t>(count_.begin(), count_.end()));
    s.put("thermostat/next_kick", next_);
  }
  void load(const StateArrays& s, std::size_t n) {
    const auto& d = s.get<double>("thermostat/white_noise_poisson", 4);
    const auto& c = s.get<std::uint64_t>("thermostat/white_noise_poisson_seed", 2);
    p_.A = d[0];
    p_.dt = d[1];
    p_.noise = static_cast<NoiseDistribution>(static_cast<int>(d[2]));
    running_ = d[3] != 0.0;
    p_.seed = c[0];
    p_.realisation = static_cast<std::uint32_t>(c[1]);
    p_.validate();
    amplitude_ = std::sqrt(p_.A * p_.dt);
    const auto& k = s.get<std::uint64_t>("thermostat/kick_count");
    const auto& t = s.get<double>("thermostat/next_kick");
    if (!(k.empty() && t.empty()) && (k.size() != n || t.size() != n))
      throw std::runtime_error("checkpoint: thermostat arrays have the wrong length");
    count_.assign(k.begin(), k.end());
    next_ = t;
  }

 private:
  // Exponential waiting time of mean dt from its own stream.
  [[nodiscard]] double waiting_time(std::uint32_t id, std::uint32_t n) const {
    const auto w = philox_block(p_.seed, p_.realisation, StreamPurpose::thermostat_poisson, id, n);
    return -p_.dt * std::log(uniform_open32(w[0]));
  }

  WhiteNoiseParameters p_{};
  double amplitude_ = 0.0;
  std::vector<std::uint32_t> count_;
  std::vector<double> next_;
  bool running_ = false;
};

}  // namespace haff::md
