#pragma once
// Counter-based random numbers (Random123 Philox; Salmon, Moraes, Dror & Shaw, SC'11, 2011).
// A stream is named by a key (seed, realisation, purpose) and a counter, so any draw can be
// reproduced from its coordinates alone: no generator state to save, identical results whatever
// the thread count, and a restart continues a stream by its counter.

#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace haff::md {

// What a stream is used for; part of the key so different uses never share numbers.
enum class StreamPurpose : std::uint32_t {
  placement = 1,
  velocities = 2,
  lattice = 3,
  thermostat_kick = 4,
  thermostat_poisson = 5,
  dsmc_collisions = 6,  // md/dsmc/: candidate pairs, acceptance, time steps, scattering
};

// 53-bit uniform on [0, 1) from 64 random bits.
[[nodiscard]] inline double uniform01(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}
// 32-bit uniform on [-1/2, 1/2) from 32 random bits (two's complement reinterpretation).
[[nodiscard]] inline double uniform_centered32(std::uint32_t bits) {
  return static_cast<double>(static_cast<std::int32_t>(bits)) * 0x1.0p-32;
}
// 32-bit uniform on (0, 1], safe for log().
[[nodiscard]] inline double uniform_open32(std::uint32_t bits) {
  return (static_cast<double>(bits) + 1.0) * 0x1.0p-32;
}

// Sequential stream over Philox4x64-10 with key (seed, realisation ^ purpose << 32): used for
// initial conditions, where draws are consumed in a fixed order.
class SequentialRng {
 public:
  SequentialRng(std::uint64_t seed, std::uint64_t realisation, StreamPurpose purpose)
      : key_{{seed, realisation ^ (static_cast<std::uint64_t>(purpose) << 48)}} {}

  std::uint64_t bits() {
    if (used_ == 4) refill();
    return block_[used_++];
  }
  double uniform() { return uniform01(bits()); }
  // Standard normal by the Box-Muller transform (Box & Muller, Ann. Math. Stat. 29, 610 (1958)).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }
  // Uniform integer in [0, n) for n < 2^53 (the bias of n 2^-53 is irrelevant here).
  std::uint64_t below(std::uint64_t n) {
    const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }

 private:
  void refill() {
    r123::Philox4x64::ctr_type ctr{{counter_, 0, 0, 0}};
    ++counter_;
    const auto out = r123::Philox4x64{}(ctr, key_);
    for (int k = 0; k < 4; ++k) block_[k] = out[k];
    used_ = 0;
  }
  r123::Philox4x64::key_type key_;
  std::uint64_t counter_ = 0;
  std::uint64_t block_[4]{};
  int used_ = 4;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Four 32-bit words for (seed, realisation, purpose, particle, event index): the thermostats'
// generator, Philox4x32-10 keyed on the 64-bit seed and counting on the other four coordinates.
// One call yields the (up to four) noise components of one kick. Particles and event indices are
// limited to 2^32 each, far beyond any run (4e9 kicks of one particle).
[[nodiscard]] inline r123::Philox4x32::ctr_type philox_block(std::uint64_t seed, std::uint32_t realisation,
                                                             StreamPurpose purpose, std::uint32_t particle,
                                                             std::uint32_t index) {
  const r123::Philox4x32::key_type key{{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  const r123::Philox4x32::ctr_type ctr{{particle, index, realisation, static_cast<std::uint32_t>(purpose)}};
  return r123::Philox4x32{}(ctr, key);
}

}  // namespace haff::md
