// Kinetic theory of rough spheres (theory/rough_spheres.hpp): limits, closed forms, the CVODE
// integration against them, and the energy-balance matrix against a Monte Carlo average of the
// collision map written here independently.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "theory/collision_frequency.hpp"
#include "theory/rough_spheres.hpp"

namespace haff::theory {
namespace {

double d_rot(int d) {
  return d * (d - 1) / 2.0;
}

TEST(RoughSpheres, SmoothLimitDecouplesRotation) {
  for (int d : {2, 3}) {
    const RoughParameters p{d, 0.8, -1.0, 0.4};
    const auto M = rough_energy_matrix(p);
    EXPECT_EQ(M[1], 0.0);
    EXPECT_EQ(M[2], 0.0);
    EXPECT_EQ(M[3], 0.0);
    EXPECT_DOUBLE_EQ(M[0], -(1.0 - 0.64) / d);  // Haff's eps/d per collision
    const auto s = rough_cooling_state(p);
    EXPECT_TRUE(std::isnan(s.ratio));
    EXPECT_DOUBLE_EQ(s.cooling_rate, (1.0 - 0.64) / d);
    const std::vector<double> tau{0.0, 10.0, 100.0};
    const auto h = integrate_rough(p, Gas{d, 0.02, 1.0, 1.0}, 1.0, 0.7, tau);
    for (std::size_t k = 0; k < tau.size(); ++k) {
      // CVODE's relative tolerance 1e-10, accumulated over the steps: 1e-7.
      EXPECT_NEAR(h.T_rot[k], 0.7, 1e-7);
      EXPECT_NEAR(h.T_tr[k], std::exp(-(1.0 - 0.64) / d * tau[k]), 1e-8 * h.T_tr[k]);
    }
    EXPECT_EQ(rough_heated_ratio(p), 0.0);
  }
}

// r = 1, beta = 1 conserves d T_tr + d_rot T_rot: the columns of M weighted by (d, d_rot) vanish,
// and the gas relaxes to equipartition.
TEST(RoughSpheres, ElasticPerfectlyRoughConservesEnergyAndEquipartitions) {
  for (int d : {2, 3})
    for (double q : {0.25, 0.4, 0.5, 1.0}) {
      const RoughParameters p{d, 1.0, 1.0, q};
      const auto M = rough_energy_matrix(p);
      EXPECT_NEAR(d * M[0] + d_rot(d) * M[2], 0.0, 1e-15);
      EXPECT_NEAR(d * M[1] + d_rot(d) * M[3], 0.0, 1e-15);
      const auto s = rough_cooling_state(p);
      EXPECT_NEAR(s.ratio, 1.0, 1e-14);
      EXPECT_NEAR(s.cooling_rate, 0.0, 1e-15);
      EXPECT_NEAR(rough_heated_ratio(p), 1.0, 1e-15);
      const std::vector<double> tau{0.0, 5.0, 50.0};
      const auto h = integrate_rough(p, Gas{d, 0.02, 1.0, 1.0}, 1.0, 0.0, tau);
      for (std::size_t k = 0; k < tau.size(); ++k) EXPECT_NEAR(d * h.T_tr[k] + d_rot(d) * h.T_rot[k], d * 1.0, 1e-8);
      EXPECT_NEAR(h.T_rot.back() / h.T_tr.back(), 1.0, 1e-8);
    }
}

// The HCS ratio is the fixed point of the ratio's own equation, and the cooling rate the common
// decay rate there; the integration started anywhere reaches both.
TEST(RoughSpheres, IntegrationReachesTheHomogeneousCoolingState) {
  for (int d : {2, 3})
    for (double beta : {-0.5, 0.0, 0.6, 1.0}) {
      const RoughParameters p{d, 0.85, beta, d == 3 ? 0.4 : 0.5};
      const auto M = rough_energy_matrix(p);
      const auto s = rough_cooling_state(p);
      const double R = s.ratio;
      EXPECT_GT(R, 0.0);
      EXPECT_NEAR(M[2] + M[3] * R, -s.cooling_rate * R, 1e-14);
      EXPECT_NEAR(M[0] + M[1] * R, -s.cooling_rate, 1e-14);
      EXPECT_GT(s.relaxation_rate, s.cooling_rate);
      const Gas gas{d, 0.02, 1.0, 1.0};
      // The ratio relaxes at the difference of the two rates.
      const double tau_end = 40.0 / (s.relaxation_rate - s.cooling_rate);
      const std::vector<double> tau{0.0, tau_end, tau_end + 1.0};
      const auto h = integrate_rough(p, gas, 1.0, 0.0, tau);
      EXPECT_NEAR(h.T_rot[1] / h.T_tr[1], R, 1e-7 * R);
      EXPECT_NEAR(std::log(h.T_tr[1] / h.T_tr[2]), s.cooling_rate, 1e-7);
      // Started at the ratio, T_tr = e^(-zeta tau) exactly, and t(tau) is Haff's law.
      const auto g = integrate_rough(p, gas, 2.0, 2.0 * R, tau);
      const double zeta = s.cooling_rate, omega0 = collision_frequency_unit_temperature(gas) * std::sqrt(2.0);
      for (std::size_t k = 0; k < tau.size(); ++k) {
        EXPECT_NEAR(g.T_tr[k], 2.0 * std::exp(-zeta * tau[k]), 1e-8 * g.T_tr[k]);
        const double t = 2.0 / (zeta * omega0) * (std::exp(0.5 * zeta * tau[k]) - 1.0);
        EXPECT_NEAR(g.t[k], t, 1e-8 * (1.0 + t));
      }
    }
}

// White noise on translations only: T_rot / T_tr = q (1 + beta)/(1 + 2q - beta), T_tr from the
// translational balance; the heated integration settles there.
TEST(RoughSpheres, HeatedSteadyState) {
  for (int d : {2, 3}) {
    const RoughParameters p{d, 0.8, 0.3, 0.4};
    const double R = 0.4 * 1.3 / (1.0 + 0.8 - 0.3);
    EXPECT_NEAR(rough_heated_ratio(p), R, 1e-15);
    const auto M = rough_energy_matrix(p);
    EXPECT_NEAR(M[2] + M[3] * R, 0.0, 1e-15);
    const Gas gas{d, 0.02, 1.0, 1.0};
    const double H = 1e-3;
    const double Ts = rough_heated_temperature(p, gas, H);
    const double omega = collision_frequency_unit_temperature(gas) * std::sqrt(Ts);
    EXPECT_NEAR(omega * (M[0] + M[1] * R) * Ts + H, 0.0, 1e-14);
    const std::vector<double> tau{400.0};
    const auto h = integrate_rough(p, gas, 1.0, 0.0, tau, H);
    EXPECT_NEAR(h.T_tr[0], Ts, 1e-7 * Ts);
    EXPECT_NEAR(h.T_rot[0] / h.T_tr[0], R, 1e-7);
  }
}

// The energy balances against the collision map itself: Gaussian translational velocities at
// T_tr and surface speeds w = sigma omega / 2 at T_rot (per component q m <w_a^2> = T_rot),
// contacts weighted by the approach speed |u.n|. dT_tr/dtau = <dE_tr>/d and dT_rot/dtau =
// <dE_rot>/d_rot per collision (energies per pair, m = 1). 10^6 samples give the averages to
// ~0.2%; the tolerance is 5 standard errors of the weighted means.
template <int D>
void check_against_monte_carlo(double r, double beta, double q, double T_tr, double T_rot) {
  std::mt19937_64 gen(2024);
  std::normal_distribution<double> gauss;
  const double eta = q * (1.0 + beta) / (2.0 * (1.0 + q));
  const int S = D == 3 ? 3 : 1;
  double sw = 0, s_tr = 0, s_rot = 0, s2_tr = 0, s2_rot = 0;
  double sw2 = 0;
  for (int k = 0; k < 1'000'000; ++k) {
    std::array<double, 3> n{}, u{}, W{}, nW{}, g{};
    double len = 0.0;
    for (int a = 0; a < D; ++a) {
      n[a] = gauss(gen);
      len += n[a] * n[a];
      u[a] = std::sqrt(2.0 * T_tr) * gauss(gen);
    }
    for (int a = 0; a < D; ++a) n[a] /= std::sqrt(len);
    for (int a = 0; a < S; ++a) W[D == 3 ? a : 2] = std::sqrt(2.0 * T_rot / q) * gauss(gen);
    nW = {n[1] * W[2] - n[2] * W[1], n[2] * W[0] - n[0] * W[2], n[0] * W[1] - n[1] * W[0]};
    double un = 0.0;
    for (int a = 0; a < 3; ++a) {
      g[a] = u[a] + nW[a];
      un += u[a] * n[a];
    }
    if (un >= 0.0) continue;
    std::array<double, 3> gt{};
    double gt2 = 0.0, ugt = 0.0;
    for (int a = 0; a < 3; ++a) {
      gt[a] = g[a] - un * n[a];
      gt2 += gt[a] * gt[a];
      ugt += u[a] * gt[a];
    }
    // Pair energies: translational m |u|^2 / 4 (the centre of mass keeps its own), rotational
    // q m (|w_i|^2 + |w_j|^2) / 2 changed by the common increment delta = (eta/q) n x g_t.
    const double dE_tr = 0.25 * (r * r - 1.0) * un * un + eta * eta * gt2 - eta * ugt;
    const std::array<double, 3> delta{eta / q * (n[1] * gt[2] - n[2] * gt[1]), eta / q * (n[2] * gt[0] - n[0] * gt[2]),
                                      eta / q * (n[0] * gt[1] - n[1] * gt[0])};
    double dW = 0.0, d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      dW += delta[a] * W[a];
      d2 += delta[a] * delta[a];
    }
    const double dE_rot = q * (dW + d2);
    const double w = -un;
    sw += w;
    sw2 += w * w;
    s_tr += w * dE_tr;
    s_rot += w * dE_rot;
    s2_tr += w * dE_tr * dE_tr;
    s2_rot += w * dE_rot * dE_rot;
  }
  const double mean_tr = s_tr / sw, mean_rot = s_rot / sw;
  // Effective sample size of a weighted mean (Kish): (sum w)^2 / sum w^2.
  const double n_eff = sw * sw / sw2;
  const double se_tr = std::sqrt((s2_tr / sw - mean_tr * mean_tr) / n_eff);
  const double se_rot = std::sqrt((s2_rot / sw - mean_rot * mean_rot) / n_eff);
  const auto M = rough_energy_matrix(RoughParameters{D, r, beta, q});
  EXPECT_NEAR(mean_tr / D, M[0] * T_tr + M[1] * T_rot, 5.0 * se_tr / D);
  EXPECT_NEAR(mean_rot / d_rot(D), M[2] * T_tr + M[3] * T_rot, 5.0 * se_rot / d_rot(D));
}
TEST(RoughSpheres, EnergyBalancesMatchTheCollisionMap) {
  check_against_monte_carlo<3>(0.7, 0.4, 0.4, 1.0, 0.6);
  check_against_monte_carlo<3>(0.9, -0.5, 0.25, 1.3, 2.0);
  check_against_monte_carlo<2>(0.7, 0.4, 0.5, 1.0, 0.6);
}

TEST(RoughSpheres, RefusesBadInput) {
  EXPECT_THROW(rough_energy_matrix(RoughParameters{3, 0.8, 1.5, 0.4}), std::invalid_argument);
  EXPECT_THROW(rough_energy_matrix(RoughParameters{3, 0.8, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(rough_energy_matrix(RoughParameters{4, 0.8, 0.0, 0.4}), std::invalid_argument);
  EXPECT_THROW(rough_heated_temperature(RoughParameters{3, 1.0, 1.0, 0.4}, Gas{}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace haff::theory
