// The collision rates of the mixture theory against Monte Carlo averages of the collision map and
// of the kick, both written here independently of theory/: the Maxwellian partial cooling rates
// and collision frequencies at unequal masses and temperatures, the nine generated first-Sonine
// rates (theory/mixture_sonine_rates.cpp), and the per-species heating of the white-noise kick
// with the mass-weighted momentum removal, under both noise conventions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "theory/mixture.hpp"
#include "theory/mixture_sonine_rates.hpp"

namespace haff::theory {
namespace {

// E[Theta(g_n) g_n Delta psi W] for psi = 1, v^2, v^4 of particle i and the weights W = 1,
// S2(c_i^2), S2(c_j^2), sampled from Maxwellians of variances p_i, p_j per component, the
// contact normal e_1 pointing from i to j, v_i' = v_i - mu_ji (1 + r) g_n e_1. The weights are
// unbounded polynomials: with 3 10^6 pairs the standard error of the Sonine-weighted rates is 3-4%
// of their size (0.1-0.5% for the Maxwellian ones); the tolerance is 5 standard errors of each mean.
// (Equal temperatures and masses are checked exactly by the one-species tests of test_mixture.cpp.)
template <int D>
void check_pair_rates(double m_i, double m_j, double r, double T_i, double T_j, unsigned seed, int samples) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> gauss;
  const double p_i = T_i / m_i, p_j = T_j / m_j;
  const double mu = m_j / (m_i + m_j);
  const auto S2 = [](double x) { return x * x / 2.0 - (D + 2.0) * x / 2.0 + D * (D + 2.0) / 8.0; };
  double sum[3][3] = {}, sum2[3][3] = {};
  for (int k = 0; k < samples; ++k) {
    std::array<double, D> vi{}, vj{};
    for (int a = 0; a < D; ++a) {
      vi[a] = std::sqrt(p_i) * gauss(gen);
      vj[a] = std::sqrt(p_j) * gauss(gen);
    }
    const double g = vi[0] - vj[0];
    if (g <= 0.0) continue;  // receding: no collision
    std::array<double, D> vip = vi;
    vip[0] -= mu * (1.0 + r) * g;
    double V = 0.0, Vp = 0.0, Vj = 0.0;
    for (int a = 0; a < D; ++a) {
      V += vi[a] * vi[a];
      Vp += vip[a] * vip[a];
      Vj += vj[a] * vj[a];
    }
    const double dpsi[3] = {1.0, Vp - V, Vp * Vp - V * V};
    const double w[3] = {1.0, S2(V / (2.0 * p_i)), S2(Vj / (2.0 * p_j))};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double y = g * dpsi[a] * w[b];
        sum[a][b] += y;
        sum2[a][b] += y * y;
      }
  }
  const MixturePairRates K = mixture_pair_rates(D, mu * (1.0 + r), p_i, p_j);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double mean = sum[a][b] / samples;
      const double se = std::sqrt((sum2[a][b] / samples - mean * mean) / samples);
      EXPECT_NEAR(K.rate[a][b], mean, 5.0 * se + 1e-12) << "d = " << D << ", psi " << a << ", weight " << b;
    }
}

TEST(MixtureRates, GeneratedRatesMatchTheCollisionMap) {
  check_pair_rates<3>(1.0, 3.0, 0.8, 1.4, 0.7, 31, 3'000'000);
  check_pair_rates<2>(1.0, 4.0, 0.7, 0.9, 1.6, 21, 3'000'000);
  check_pair_rates<3>(2.5, 1.0, 0.6, 0.5, 1.1, 32, 1'000'000);
  check_pair_rates<2>(3.0, 1.0, 0.95, 2.0, 0.6, 22, 1'000'000);
}

// Elastic collisions conserve the pair's energy collision by collision, so for every pair of
// temperatures and Sonine coefficients m_i K_ij[v^2] + m_j K_ji[v^2] = 0 (the weight a_i of i is
// the weight a_j of the partner): an exact identity at unequal temperatures. Inelastic: the pair
// loses energy, the sum is negative for Maxwellians.
TEST(MixtureRates, ElasticPairConservesEnergy) {
  for (int d : {2, 3})
    for (double m_j : {0.3, 1.0, 5.0}) {
      const double m_i = 1.0, T_i = 1.7, T_j = 0.4;
      const auto Kij = mixture_pair_rates(d, 2.0 * m_j / (m_i + m_j), T_i / m_i, T_j / m_j);
      const auto Kji = mixture_pair_rates(d, 2.0 * m_i / (m_i + m_j), T_j / m_j, T_i / m_i);
      for (int w = 0; w < 3; ++w) {
        const int partner = w == 0 ? 0 : 3 - w;
        const double scale = std::abs(m_i * Kij.rate[1][w]) + std::abs(m_j * Kji.rate[1][partner]);
        EXPECT_NEAR(m_i * Kij.rate[1][w] + m_j * Kji.rate[1][partner], 0.0, 1e-14 * scale)
            << d << " " << m_j << " " << w;
      }
      EXPECT_NEAR(Kij.rate[0][0], Kji.rate[0][0], 1e-15);  // one collision counted by both
      const auto Iij = mixture_pair_rates(d, 1.8 * m_j / (m_i + m_j), T_i / m_i, T_j / m_j);
      const auto Iji = mixture_pair_rates(d, 1.8 * m_i / (m_i + m_j), T_j / m_j, T_i / m_i);
      EXPECT_LT(m_i * Iij.rate[1][0] + m_j * Iji.rate[1][0], 0.0);
    }
}

// zeta_ij and omega_ij of the mixture: the hand-written Maxwellian forms of theory/mixture.cpp
// equal the generated rates (c_ij K / (d p_i)), and the Sonine terms enter linearly.
TEST(MixtureRates, CoolingRatesAreTheGeneratedSecondMoment) {
  for (int d : {2, 3}) {
    Mixture m{d, 0.05, {{1.0, 1.0, 0.3}, {3.0, 1.6, 0.7}}, {0.7, 0.8, 0.8, 0.9}};
    const std::vector<double> T{1.3, 0.6}, a{0.02, -0.03};
    const auto chi = contact_values(m);
    const auto zeta = partial_cooling_rates(m, T);
    const auto zeta_a = partial_cooling_rates(m, T, a);
    const auto omega = collision_frequencies(m, T);
    const auto omega_a = collision_frequencies(m, T, a);
    const double Sd = d == 3 ? 4.0 * std::numbers::pi : 2.0 * std::numbers::pi;
    for (int i = 0; i < 2; ++i) {
      double z = 0.0, za = 0.0, w = 0.0, wa = 0.0;
      for (int j = 0; j < 2; ++j) {
        const double mi = m.species[i].mass, mj = m.species[j].mass;
        const double sij = 0.5 * (m.species[i].sigma + m.species[j].sigma);
        const double c = Sd * m.n * m.species[j].fraction * chi[i * 2 + j] * std::pow(sij, d - 1);
        const auto K = mixture_pair_rates(d, mj / (mi + mj) * (1.0 + m.r(i, j)), T[i] / mi, T[j] / mj);
        z -= c * K.rate[1][0] / (d * T[i] / mi);
        za -= c * (K.rate[1][0] + a[i] * K.rate[1][1] + a[j] * K.rate[1][2]) / (d * T[i] / mi);
        w += c * K.rate[0][0];
        wa += c * (K.rate[0][0] + a[i] * K.rate[0][1] + a[j] * K.rate[0][2]);
      }
      EXPECT_NEAR(zeta[i], z, 1e-13 * std::abs(z)) << d << " " << i;
      EXPECT_NEAR(zeta_a[i], za, 1e-13 * std::abs(za)) << d << " " << i;
      EXPECT_NEAR(omega[i], w, 1e-13 * w) << d << " " << i;
      EXPECT_NEAR(omega_a[i], wa, 1e-13 * wa) << d << " " << i;
    }
  }
}

// Kicks of uniform components (variance 1/12) scaled by s_i, then the mass-weighted centre-of-mass
// velocity removed: the mean gain of m_i <|dv|^2>/d per species over many kicks of a small system
// (N = 6: two of mass 3, four of mass 1, where the 1/N terms are large).
TEST(MixtureRates, HeatingRatesMatchTheKickWithMomentumRemoval) {
  constexpr int D = 3, N = 6;
  const double mass[N] = {3.0, 3.0, 1.0, 1.0, 1.0, 1.0};
  Mixture m{D, 0.02, {{3.0, 1.0, 2.0 / 6.0}, {1.0, 1.0, 4.0 / 6.0}}, {0.9, 0.9, 0.9, 0.9}};
  for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity})
    for (double m_ref : {0.0, 2.5}) {
      const MixtureHeating h{1.0, 1.0 / 12.0, N, scaling, m_ref};
      const double ref = noise_reference_mass(m, h);
      std::mt19937_64 gen(7);
      std::uniform_real_distribution<double> xi(-0.5, 0.5);
      double gain[2] = {0.0, 0.0}, gain2[2] = {0.0, 0.0};
      const int kicks = 400'000;
      for (int k = 0; k < kicks; ++k) {
        std::array<std::array<double, D>, N> dv{};
        std::array<double, D> P{};
        double M = 0.0;
        for (int p = 0; p < N; ++p) {
          const double s = scaling == NoiseScaling::force ? ref / mass[p] : 1.0;
          for (int a = 0; a < D; ++a) {
            dv[p][a] = s * xi(gen);
            P[a] += mass[p] * dv[p][a];
          }
          M += mass[p];
        }
        double e[2] = {0.0, 0.0};
        for (int p = 0; p < N; ++p) {
          double v2 = 0.0;
          for (int a = 0; a < D; ++a) v2 += std::pow(dv[p][a] - P[a] / M, 2);
          e[p < 2 ? 0 : 1] += mass[p] * v2 / D / (p < 2 ? 2.0 : 4.0);
        }
        for (int s = 0; s < 2; ++s) {
          gain[s] += e[s];
          gain2[s] += e[s] * e[s];
        }
      }
      const auto H = species_heating_rates(m, h);
      for (int s = 0; s < 2; ++s) {
        const double mean = gain[s] / kicks;
        const double se = std::sqrt((gain2[s] / kicks - mean * mean) / kicks);
        EXPECT_NEAR(H[s], mean, 5.0 * se)
            << (scaling == NoiseScaling::force ? "force" : "velocity") << " species " << s + 1 << " m_ref " << m_ref;
      }
      // The 1/N terms matter here: the thermodynamic-limit rates differ by many standard errors.
      MixtureHeating big = h;
      big.particles = 0;
      EXPECT_GT(std::abs(species_heating_rates(m, big)[0] - H[0]), 0.02 * H[0]);
    }
}

}  // namespace
}  // namespace haff::theory
