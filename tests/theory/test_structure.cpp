// Structure factors of the heated gas from linear fluctuating hydrodynamics: the elastic and
// large-k limits, the transverse law against its correlation length, the decoupled longitudinal
// limit, and the free-cooling shear mode against the stability module's growth rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "theory/stability.hpp"
#include "theory/structure.hpp"

namespace haff::theory {
namespace {

const WhiteNoiseHeating paper_heating{0.001, uniform_kick_variance, 500000};

Gas paper_gas(int d = 3) {
  Gas g;
  g.d = d;
  g.n = d == 3 ? 0.02 : 0.05;
  return g;
}

TEST(HeatedStructure, ElasticGasHasNoVelocityCorrelationsAndEquilibriumDensity) {
  for (int d : {2, 3}) {
    const Gas g = paper_gas(d);
    const std::vector<double> k{0.01, 0.1, 1.0, 10.0};
    const HeatedStructure s = heated_structure(g, 1.0, paper_heating, k);
    for (std::size_t q = 0; q < k.size(); ++q) {
      EXPECT_NEAR(s.S_perp[q], 1.0, 1e-12) << d;
      EXPECT_NEAR(s.S_par[q], 1.0, 1e-9) << d;
      EXPECT_NEAR(s.S[q], equilibrium_structure_factor(g, k[q]), 1e-9) << d;
    }
    EXPECT_TRUE(std::isinf(s.xi_perp));
    // r -> 1 from below: the excess vanishes like 1 - r^2.
    const HeatedStructure near = heated_structure(g, 1.0 - 1e-8, paper_heating, k);
    for (std::size_t q = 0; q < k.size(); ++q) {
      EXPECT_NEAR(near.S_perp[q], 1.0, 1e-4) << d;
      EXPECT_NEAR(near.S_par[q], 1.0, 1e-4) << d;
    }
  }
}

TEST(HeatedStructure, TendsToOneAtLargeK) {
  const HeatedStructure s = heated_structure(paper_gas(), 0.8, paper_heating, {30.0, 100.0});
  for (std::size_t q = 0; q < 2; ++q) {
    // 1 / (k xi_perp)^2 = 1.1e-6 at k = 30 (r = 0.8, xi_perp = 31.5).
    EXPECT_NEAR(s.S_perp[q], 1.0, 1e-5);
    EXPECT_NEAR(s.S_par[q], 1.0, 1e-5);
    EXPECT_NEAR(s.S[q], 1.0, 1e-3);  // S_eq - 1 = O(8 phi / (k sigma)^2)
  }
}

TEST(HeatedStructure, TransverseExcessIsOneOverKXiSquared) {
  for (double r : {0.6, 0.8, 0.9}) {
    const HeatedStructure s = heated_structure(paper_gas(), r, paper_heating, {0.01, 0.03, 0.3});
    for (std::size_t q = 0; q < 3; ++q) {
      const double kx = s.k[q] * s.xi_perp;
      EXPECT_NEAR((s.S_perp[q] - 1.0) * kx * kx, 1.0, 1e-12) << r;
    }
    EXPECT_NEAR(s.xi_perp, std::sqrt(2.0 * s.hydro.nu / s.hydro.zeta), 1e-9 * s.xi_perp);
    // More dissipation, shorter correlation length.
    if (r == 0.6) {
      EXPECT_LT(s.xi_perp, heated_structure(paper_gas(), 0.9, paper_heating, {1.0}).xi_perp);
    }
  }
}

TEST(HeatedStructure, LongitudinalExcessDecouplesAboveTheSoundScale) {
  // Where viscous damping nu_l k^2 exceeds the sound frequency k v0 and zeta by far (k = 3 at
  // r = 0.8: 17.5 against 0.5 and 0.003 per unit time), the current relaxes before it exchanges
  // with density and temperature, and S_par - 1 tends to zeta / (2 nu_l k^2), the uncoupled
  // Ornstein-Uhlenbeck value; 5% covers the coupling, of order (k v0 / (nu_l k^2))^2 = 1e-3.
  const Gas g = paper_gas();
  const HeatedStructure s0 = heated_structure(g, 0.8, paper_heating, {1.0});
  const double nu_l = s0.hydro.nu_longitudinal, zeta = s0.hydro.zeta;
  const double k = 3.0;
  const HeatedStructure s = heated_structure(g, 0.8, paper_heating, {k});
  EXPECT_NEAR((s.S_par[0] - 1.0) / (zeta / (2.0 * nu_l * k * k)), 1.0, 0.05);
}

TEST(HeatedStructure, DecayRateOfFPerpIsTheShearRateInBothClocks) {
  const HeatedStructure s = heated_structure(paper_gas(), 0.9, paper_heating, {0.05});
  EXPECT_NEAR(s.shear_rate_t[0], s.hydro.nu * 0.0025, 1e-15);
  EXPECT_NEAR(s.shear_rate_tau[0], s.shear_rate_t[0] / s.hydro.omega, 1e-15);
}

TEST(HeatedStructure, ThreeDimensionalTailsFollowFromTheCorrelationLengths) {
  const Gas g = paper_gas();
  const HeatedStructure s = heated_structure(g, 0.8, paper_heating, {0.1});
  ASSERT_TRUE(std::isfinite(s.xi_par));
  EXPECT_GT(s.xi_par, 0.0);
  EXPECT_NEAR(s.tail_par, 1.0 / (4.0 * std::numbers::pi * g.n * s.xi_perp * s.xi_perp), 1e-15);
  EXPECT_NEAR(s.tail_perp,
              (1.0 / (s.xi_perp * s.xi_perp) + 1.0 / (s.xi_par * s.xi_par)) / (8.0 * std::numbers::pi * g.n), 1e-15);
}

TEST(BoxWaveNumbers, AreTheDistinctLatticeLengthsThenLogSpaced) {
  const auto k = box_wave_numbers(3, 10.0, 9, 2, 4.0);
  const double u = 2.0 * std::numbers::pi / 10.0;
  const std::vector<double> m{1, 2, 3, 4, 5, 6, 8, 9};  // 7 is no sum of three squares
  ASSERT_EQ(k.size(), m.size() + 2);
  for (std::size_t q = 0; q < m.size(); ++q) EXPECT_NEAR(k[q], u * std::sqrt(m[q]), 1e-12);
  EXPECT_NEAR(k.back(), 4.0, 1e-12);
}

TEST(CoolingTransverseStructure, GrowsAtTheShearModeRateOfTheStabilityModule) {
  const Gas g = paper_gas();
  for (double L : {100.0, 292.4}) {
    const double k = 2.0 * std::numbers::pi / L;
    const BoxStability b = box_stability(g, 0.8, L);
    // |w_perp|^2 grows at twice the amplitude's rate.
    EXPECT_NEAR(cooling_transverse_rate(g, 0.8, k), 2.0 * b.shear_growth_rate_per_collision, 1e-12);
    const auto X = cooling_transverse_structure(g, 0.8, k, {0.0, 1.0, 400.0});
    EXPECT_NEAR(X[0], 1.0, 1e-15);
    if (b.shear_unstable) {
      EXPECT_GT(X[2], 100.0);  // exponential growth below k_c
    } else {
      // Stable: X relaxes to eta* k*^2 / (eta* k*^2 - zeta*) > 1 from below.
      const HcsStability st = hcs_stability(g, 0.8);
      const double ek = st.transport.eta_star * std::pow(k * st.length_unit, 2);
      EXPECT_NEAR(X[2], ek / (ek - st.transport.zeta_star), 1e-6);
      EXPECT_GT(X[1], 1.0);
    }
  }
}

}  // namespace
}  // namespace haff::theory
