#include "md/init/velocities.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "md/common/random.hpp"

namespace haff::md {

template <int D>
std::vector<Vec<D>> draw_velocities(std::size_t n, VelocityDistribution dist, double T0, double mass,
                                    std::uint64_t seed, std::uint64_t realisation) {
  if (n < 2) throw std::invalid_argument("the particle number N must be at least 2");
  if (!(T0 > 0.0) || !std::isfinite(T0))
    throw std::invalid_argument(fmt::format("initial.T0 must be a positive number, got {}", T0));
  if (!(mass > 0.0)) throw std::invalid_argument(fmt::format("the mass m must be positive, got {}", mass));
  SequentialRng rng(seed, realisation, StreamPurpose::velocities);
  std::vector<Vec<D>> v(n);
  for (auto& vi : v)
    for (auto& c : vi) c = dist == VelocityDistribution::gaussian ? rng.normal() : rng.uniform() - 0.5;
  Vec<D> mean{};
  for (const auto& vi : v)
    for (int k = 0; k < D; ++k) mean[k] += vi[k];
  for (int k = 0; k < D; ++k) mean[k] /= static_cast<double>(n);
  double sum2 = 0.0;
  for (auto& vi : v)
    for (int k = 0; k < D; ++k) {
      vi[k] -= mean[k];
      sum2 += vi[k] * vi[k];
    }
  const double scale = std::sqrt(T0 * static_cast<double>(D * n) / (mass * sum2));
  // Integer grid: k_i = round(v_i / q); fix sum_i k_i = 0 by unit steps on the first |S| particles.
  const double q = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(std::sqrt(T0 / mass)))) - 40);
  for (int k = 0; k < D; ++k) {
    std::vector<long long> units(n);
    long long total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      units[i] = std::llround(v[i][k] * scale / q);
      total += units[i];
    }
    const long long step = total > 0 ? -1 : 1;
    for (std::size_t i = 0; total != 0; i = (i + 1) % n) {
      units[i] += step;
      total += step;
    }
    for (std::size_t i = 0; i < n; ++i) v[i][k] = static_cast<double>(units[i]) * q;
  }
  return v;
}

template <int D>
std::vector<Vec<D>> draw_mixture_velocities(const std::vector<double>& masses, VelocityDistribution dist, double T0,
                                            std::uint64_t seed, std::uint64_t realisation) {
  const std::size_t n = masses.size();
  std::vector<Vec<D>> v = draw_velocities<D>(n, dist, T0, 1.0, seed, realisation);
  Vec<D> P{};
  double M = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(masses[i] > 0.0)) throw std::invalid_argument(fmt::format("the mass m must be positive, got {}", masses[i]));
    const double f = 1.0 / std::sqrt(masses[i]);
    for (int k = 0; k < D; ++k) {
      v[i][k] *= f;
      P[k] += masses[i] * v[i][k];
    }
    M += masses[i];
  }
  double e = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < D; ++k) {
      v[i][k] -= P[k] / M;
      e += masses[i] * v[i][k] * v[i][k];
    }
  const double scale = std::sqrt(T0 * static_cast<double>(D * n) / e);
  for (auto& vi : v)
    for (auto& c : vi) c *= scale;
  return v;
}

template std::vector<Vec<2>> draw_mixture_velocities<2>(const std::vector<double>&, VelocityDistribution, double,
                                                        std::uint64_t, std::uint64_t);
template std::vector<Vec<3>> draw_mixture_velocities<3>(const std::vector<double>&, VelocityDistribution, double,
                                                        std::uint64_t, std::uint64_t);

template std::vector<Vec<2>> draw_velocities<2>(std::size_t, VelocityDistribution, double, double, std::uint64_t,
                                                std::uint64_t);
template std::vector<Vec<3>> draw_velocities<3>(std::size_t, VelocityDistribution, double, double, std::uint64_t,
                                                std::uint64_t);

}  // namespace haff::md
