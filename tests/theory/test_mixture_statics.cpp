// Contact values chi_ij of a hard-sphere (BMCSL) and hard-disk mixture (closed_form/mixture_statics.hpp):
// the one-component limits, the BMCSL contact value in Boublik's xi variables written here
// independently, the 2D form in the radii of Jenkins & Mancini, and symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "theory/closed_form/mixture_statics.hpp"
#include "theory/closed_form/statics.hpp"
#include "theory/mixture.hpp"
#include "theory/statics.hpp"

namespace haff::theory {
namespace {

// Equal diameters (or one species) give Carnahan-Starling (3D) and Henderson (2D) for every pair.
TEST(MixtureStatics, EqualDiametersGiveTheOneComponentContactValue) {
  for (int d : {2, 3})
    for (double n : {0.02, 0.2, 0.45}) {
      const std::vector<double> x{0.3, 0.7}, sigma{1.3, 1.3};
      const auto chi = closed_form::mixture_contact_values(d, n, x, sigma);
      const double phi = closed_form::packing_fraction(d, n, 1.3);
      EXPECT_NEAR(closed_form::mixture_packing_fraction(d, n, x, sigma), phi, 1e-15);
      for (double c : chi) EXPECT_NEAR(c, contact_value(d, phi), 1e-13 * c) << d << " " << n;
      const std::vector<double> one{1.0}, s1{1.3};
      EXPECT_NEAR(closed_form::mixture_contact_values(d, n, one, s1)[0], contact_value(d, phi), 1e-13);
    }
}

// BMCSL in Boublik's variables xi_k = (pi/6) n sum x_l sigma_l^k, D_ij = sigma_i sigma_j/(sigma_i + sigma_j):
// g_ij = 1/(1 - xi3) + 3 xi2 D_ij/(1 - xi3)^2 + 2 xi2^2 D_ij^2/(1 - xi3)^3.
TEST(MixtureStatics, HardSpheresAreBoublikMansoori) {
  const std::vector<double> x{0.2, 0.5, 0.3}, sigma{1.0, 2.0, 0.7};
  const double n = 0.08;
  const auto chi = closed_form::mixture_contact_values(3, n, x, sigma);
  double xi2 = 0.0, xi3 = 0.0;
  for (int l = 0; l < 3; ++l) {
    xi2 += std::numbers::pi / 6.0 * n * x[l] * sigma[l] * sigma[l];
    xi3 += std::numbers::pi / 6.0 * n * x[l] * sigma[l] * sigma[l] * sigma[l];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double D = sigma[i] * sigma[j] / (sigma[i] + sigma[j]);
      const double g =
          1.0 / (1.0 - xi3) + 3.0 * xi2 * D / std::pow(1.0 - xi3, 2) + 2.0 * xi2 * xi2 * D * D / std::pow(1.0 - xi3, 3);
      EXPECT_NEAR(chi[i * 3 + j], g, 1e-14 * g) << i << j;
      EXPECT_EQ(chi[i * 3 + j], chi[j * 3 + i]);
    }
  // The larger pair is more correlated at contact.
  EXPECT_GT(chi[1 * 3 + 1], chi[0 * 3 + 0]);
  EXPECT_GT(chi[0 * 3 + 0], chi[2 * 3 + 2]);
}

// Disks in the radii R_i of Jenkins & Mancini: g_ij = 1/(1 - nu) + (9/8) nu/(1 - nu)^2
// R_i R_j/(R_i + R_j) sum n_k R_k / sum n_k R_k^2, nu the area fraction.
TEST(MixtureStatics, HardDisksAreJenkinsMancini) {
  const std::vector<double> x{0.4, 0.6}, sigma{1.0, 1.8};
  const double n = 0.2;
  const auto chi = closed_form::mixture_contact_values(2, n, x, sigma);
  double nu = 0.0, s1 = 0.0, s2 = 0.0;
  for (int l = 0; l < 2; ++l) {
    const double R = sigma[l] / 2.0;
    nu += std::numbers::pi * n * x[l] * R * R;
    s1 += n * x[l] * R;
    s2 += n * x[l] * R * R;
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double Ri = sigma[i] / 2.0, Rj = sigma[j] / 2.0;
      const double g = 1.0 / (1.0 - nu) + 9.0 / 8.0 * nu / std::pow(1.0 - nu, 2) * Ri * Rj / (Ri + Rj) * s1 / s2;
      EXPECT_NEAR(chi[i * 2 + j], g, 1e-14 * g) << i << j;
    }
}

// The theory's mixture uses the same values; a tracer species still has contact values (its
// diameter enters z_ij, not the moments).
TEST(MixtureStatics, TheoryUsesTheClosedForms) {
  const Mixture m = binary_mixture({3, 0.1, 2.0, 2.0, 0.0, 0.9, 0.9, 0.9});
  const auto chi = contact_values(m);
  const std::vector<double> x{0.0, 1.0}, sigma{2.0, 1.0};
  EXPECT_EQ(chi, closed_form::mixture_contact_values(3, 0.1, x, sigma));
  EXPECT_NEAR(chi[3], contact_value(3, packing_fraction(3, 0.1, 1.0)), 1e-14);
  EXPECT_GT(chi[0], chi[3]);
  EXPECT_NEAR(packing_fraction(m), packing_fraction(3, 0.1, 1.0), 1e-16);
}

}  // namespace
}  // namespace haff::theory
