#pragma once
// The random increments of the white-noise thermostats: components of xi uniform on [-1/2, 1/2)
// (variance 1/12; the paper's choice after Williams & MacKintosh, Phys. Rev. E 54, R9 (1996)) or
// Gaussian with the same variance. Drawn from one Philox4x32 block addressed by (seed,
// realisation, purpose, particle identity, kick index), so a kick is reproducible from its
// coordinates alone.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "md/common/enumerations.hpp"
#include "md/common/random.hpp"
#include "md/common/vec.hpp"

namespace haff::md {

// xi for one kick, variance 1/12 per component.
template <int D>
[[nodiscard]] inline Vec<D> white_noise_increment(NoiseDistribution dist, std::uint64_t seed, std::uint32_t realisation,
                                                  StreamPurpose purpose, std::uint32_t particle, std::uint32_t kick) {
  const auto w = philox_block(seed, realisation, purpose, particle, kick);
  Vec<D> xi;
  if (dist == NoiseDistribution::uniform) {
    for (int k = 0; k < D; ++k) xi[k] = uniform_centered32(w[k]);
    return xi;
  }
  // Box-Muller on two pairs of 32-bit uniforms [Box & Muller, Ann. Math. Stat. 29, 610 (1958)];
  // the 32-bit resolution truncates |z| at 6.7, a probability of 2e-11.
  constexpr double s = 0.28867513459481288225;  // 1/sqrt(12)
  const double r0 = std::sqrt(-2.0 * std::log(uniform_open32(w[0]))) * s;
  const double a0 = 2.0 * std::numbers::pi * uniform_centered32(w[1]);
  xi[0] = r0 * std::cos(a0);
  xi[1] = r0 * std::sin(a0);
  if constexpr (D == 3) {
    const double r1 = std::sqrt(-2.0 * std::log(uniform_open32(w[2]))) * s;
    xi[2] = r1 * std::cos(2.0 * std::numbers::pi * uniform_centered32(w[3]));
  }
  return xi;
}

}  // namespace haff::md
