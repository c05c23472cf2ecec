#pragma once
// The paper's white-noise thermostat [Williams & MacKintosh, Phys. Rev. E 54, R9 (1996)]: at
// every t = t_start + k dt (k = 1, 2, ...) every velocity receives v += sqrt(A dt) xi, then the
// centre-of-mass velocity is subtracted from every particle. Each kick adds A dt / 12 to the
// variance of every component, so the temperature gains d A/12 (1 - 1/N) / d = (A/12)(1 - 1/N)
// per unit time on average, whatever dt (the (1 - 1/N) is the centre-of-mass removal).
//
// Random numbers: Philox block (seed, realisation, thermostat_kick, particle identity, k), so a
// kick does not depend on memory order or thread count, and a restart continues the stream from
// the saved kick index.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/common/vec.hpp"
#include "md/thermostats/noise.hpp"
#include "md/thermostats/thermostat.hpp"

namespace haff::md {

// The kick parameters (md/thermostats/thermostat.hpp).
using WhiteNoiseParameters = ThermostatParameters;

template <int D>
class WhiteNoise {
 public:
  static constexpr const char* name = "white_noise";
  static constexpr std::array keys{noise_strength_key, kick_interval_key, noise_distribution_key, noise_scaling_key};
  static constexpr bool has_global_actions = true;
  static constexpr bool has_particle_events = false;
  static constexpr bool global_action_changes_all = true;

  WhiteNoise() = default;
  explicit WhiteNoise(const WhiteNoiseParameters& p) : p_(p), amplitude_(std::sqrt(p.A * p.dt)) { p_.validate(); }
  [[nodiscard]] const WhiteNoiseParameters& parameters() const { return p_; }
  [[nodiscard]] std::uint64_t kicks() const { return k_; }

  [[nodiscard]] double next_global_time() const {
    return running_ ? start_ + static_cast<double>(k_ + 1) * p_.dt : std::numeric_limits<double>::infinity();
  }
  void begin_global(double) {}
  void kick(std::uint32_t id, Vec<D>& v) const {
    const Vec<D> xi = white_noise_increment<D>(p_.noise, p_.seed, p_.realisation, StreamPurpose::thermostat_kick, id,
                                               static_cast<std::uint32_t>(k_));
    for (int k = 0; k < D; ++k) v[k] += amplitude_ * xi[k];
  }
  [[nodiscard]] bool removes_centre_of_mass() const { return p_.remove_centre_of_mass; }
  void end_global() { ++k_; }
  [[nodiscard]] double particle_time(std::uint32_t) const { return std::numeric_limits<double>::infinity(); }
  void particle_kick(std::uint32_t, std::uint32_t, Vec<D>&, double) {}

  // Kicks at start + dt, start + 2 dt, ...; the kick counter continues across start() calls.
  void start(double t, const std::vector<std::uint32_t>&) {
    running_ = true;
    start_ = t - static_cast<double>(k_) * p_.dt;
  }
  void stop() { running_ = false; }
  void shift_time(double t0) { start_ -= t0; }
  void permute(const std::vector<std::uint32_t>&) {}
  void save(StateArrays& s) const {
    s.put("thermostat/white_noise",
          std::vector<double>{p_.A, p_.dt, static_cast<double>(p_.noise), p_.remove_centre_of_mass ? 1.0 : 0.0, start_,
                              running_ ? 1.0 : 0.0});
    s.put("thermostat/white_noise_counters", std::vector<std::uint64_t>{p_.seed, p_.realisation, k_});
  }
  void load(const StateArrays& s, std::size_t) {
    const auto& d = s.get<double>("thermostat/white_noise", 6);
    const auto& c = s.get<std::uint64_t>("thermostat/white_noise_counters", 3);
    p_.A = d[0];
    p_.dt = d[1];
    p_.noise = static_cast<NoiseDistribution>(static_cast<int>(d[2]));
    p_.remove_centre_of_mass = d[3] != 0.0;
    start_ = d[4];
    running_ = d[5] != 0.0;
    p_.seed = c[0];
    p_.realisation = static_cast<std::uint32_t>(c[1]);
    k_ = c[2];
    p_.validate();
    amplitude_ = std::sqrt(p_.A * p_.dt);
  }

 private:
  WhiteNoiseParameters p_{};
  double amplitude_ = 0.0;
  double start_ = 0.0;
  std::uint64_t k_ = 0;  // kicks done
  bool running_ = false;
};

}  // namespace haff::md
