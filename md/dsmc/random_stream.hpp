#pragma once
// The random stream of a DSMC run: Random123 Philox4x64-10 (Salmon, Moraes, Dror & Shaw, SC'11,
// 2011) keyed on (seed, realisation, purpose) exactly like md/common/random.hpp's SequentialRng, but
// handing out 32-bit words from a buffer of 128 filled in one loop: a candidate pair costs four
// 32-bit words, and filling the buffer in a batch lets the independent Philox blocks overlap in
// the pipeline (about 1.3 ns per 32-bit word here against 2.6 ns one block at a time).
//
// The stream position (block counter, index in the buffer) is the whole state: save() and
// restore() continue the stream bit for bit.

#include <Random123/philox.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "md/common/random.hpp"
#include "md/common/vec.hpp"

namespace haff::md::dsmc {

class RandomStream {
 public:
  static constexpr int buffer_words = 128;  // 32-bit words per refill (32 Philox blocks)

  RandomStream(std::uint64_t seed = 1, std::uint64_t realisation = 0,
               StreamPurpose purpose = StreamPurpose::dsmc_collisions)
      : key_{{seed, realisation ^ (static_cast<std::uint64_t>(purpose) << 48)}} {}

  // Next 32 random bits.
  [[gnu::always_inline]] std::uint32_t next32() {
    if (used_ == buffer_words) refill();
    return buffer_[used_++];
  }
  // The next k <= 8 words at once, consecutive in the buffer (one bounds check instead of k; the
  // words left over at the end of a buffer are skipped, deterministically).
  template <int k>
  [[gnu::always_inline]] const std::uint32_t* take() {
    static_assert(k > 0 && k <= 8);
    if (used_ > buffer_words - k) refill();
    const std::uint32_t* w = &buffer_[static_cast<std::size_t>(used_)];
    used_ += k;
    return w;
  }
  static double to_uniform_open(std::uint32_t w) { return (static_cast<double>(w) + 1.0) * 0x1.0p-32; }
  static double to_uniform(std::uint32_t w) { return static_cast<double>(w) * 0x1.0p-32; }
  static double to_uniform_symmetric(std::uint32_t w) {
    return static_cast<double>(static_cast<std::int32_t>(w)) * 0x1.0p-31;
  }
  // Lemire's method on a given first word; further words, if rejected, from the stream.
  [[gnu::always_inline]] std::uint32_t below_from(std::uint32_t w, std::uint32_t n, std::uint32_t threshold) {
    std::uint64_t m = static_cast<std::uint64_t>(w) * n;
    while (static_cast<std::uint32_t>(m) < threshold) m = static_cast<std::uint64_t>(next32()) * n;
    return static_cast<std::uint32_t>(m >> 32);
  }

  // Next 64 random bits (two words).
  std::uint64_t next64() {
    const std::uint64_t hi = next32();
    return (hi << 32) | next32();
  }
  // Uniform on (0, 1] with 32-bit resolution: safe for log() and for products.
  double uniform_open() { return to_uniform_open(next32()); }
  // Uniform on [0, 1) with 32-bit resolution.
  double uniform() { return to_uniform(next32()); }
  // Uniform on [0, 1) with 53-bit resolution (two words).
  double uniform53() { return static_cast<double>(next64() >> 11) * 0x1.0p-53; }
  // Uniform on [-1, 1) with 32-bit resolution.
  double uniform_symmetric() { return to_uniform_symmetric(next32()); }

  // Uniform integer in [0, n), 0 < n < 2^32, without bias: Lemire's multiply-and-reject method
  // (D. Lemire, ACM Trans. Model. Comput. Simul. 29, 3 (2019)). `threshold` is (2^32 - n) mod n,
  // precomputed by the caller with rejection_threshold(n); a word is rejected with probability
  // threshold / 2^32 < n / 2^32.
  [[gnu::always_inline]] std::uint32_t below(std::uint32_t n, std::uint32_t threshold) {
    std::uint64_t m = static_cast<std::uint64_t>(next32()) * n;
    while (static_cast<std::uint32_t>(m) < threshold) m = static_cast<std::uint64_t>(next32()) * n;
    return static_cast<std::uint32_t>(m >> 32);
  }
  static std::uint32_t rejection_threshold(std::uint32_t n) { return static_cast<std::uint32_t>(-n) % n; }

  // Standard normal by the polar method (Marsaglia & Bray, SIAM Review 6, 260 (1964)); the second
  // value of each pair is kept for the next call.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double a, b, s;
    do {
      a = uniform_symmetric();
      b = uniform_symmetric();
      s = a * a + b * b;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = b * f;
    has_spare_ = true;
    return a * f;
  }

  // Stream position, for checkpoints.
  struct Position {
    std::uint64_t blocks;  // Philox blocks consumed by completed refills
    std::uint32_t used;    // words of the current buffer already handed out
    bool has_spare;
    double spare;
  };
  [[nodiscard]] Position position() const { return {counter_, static_cast<std::uint32_t>(used_), has_spare_, spare_}; }
  void restore(const Position& p) {
    // Regenerate the buffer that was current: the blocks before p.blocks filled it.
    if (p.used > buffer_words) throw std::invalid_argument("RandomStream: buffer position out of range");
    counter_ = p.blocks - (p.blocks >= blocks_per_refill ? blocks_per_refill : p.blocks);
    if (p.blocks >= blocks_per_refill) refill();
    used_ = static_cast<int>(p.used);
    has_spare_ = p.has_spare;
    spare_ = p.spare;
  }

 private:
  static constexpr int blocks_per_refill = buffer_words / 8;

  [[gnu::noinline]] void refill() {
    for (int b = 0; b < blocks_per_refill; ++b) {
      const r123::Philox4x64::ctr_type ctr{{counter_ + static_cast<std::uint64_t>(b), 0, 0, 0}};
      const auto out = r123::Philox4x64{}(ctr, key_);
      for (int k = 0; k < 4; ++k) {
        buffer_[8 * b + 2 * k] = static_cast<std::uint32_t>(out[k] >> 32);
        buffer_[8 * b + 2 * k + 1] = static_cast<std::uint32_t>(out[k]);
      }
    }
    counter_ += blocks_per_refill;
    used_ = 0;
  }

  r123::Philox4x64::key_type key_;
  std::uint64_t counter_ = 0;
  std::array<std::uint32_t, buffer_words> buffer_{};
  int used_ = buffer_words;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace haff::md::dsmc
