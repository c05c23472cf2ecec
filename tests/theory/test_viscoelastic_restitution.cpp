// The viscoelastic restitution law (theory/closed_form/viscoelastic_restitution.hpp,
// viscoelastic_table.hpp): the contact ODE against the published series coefficients, the series
// against the ODE to its order, the elastic limit, monotonicity and the table's accuracy.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "theory/closed_form/viscoelastic_restitution.hpp"
#include "theory/closed_form/viscoelastic_table.hpp"

namespace haff::theory::closed_form {
namespace {

// Ramirez, Poeschel, Brilliantov & Schwager, PRE 60, 4465 (1999), as printed (5 decimals).
constexpr double published_c1 = 1.15344;
constexpr double published_c2 = 0.79826;

TEST(ViscoelasticRestitution, ClosedFormCoefficientsAreThePublishedOnes) {
  EXPECT_NEAR(viscoelastic_c1(), published_c1, 1e-5);
  EXPECT_NEAR(viscoelastic_c2(), published_c2, 1e-5);
}

// C1 and C2 recovered from the contact ODE alone. (1 - r)/gamma = C1 - C2 gamma + O(gamma^(3/2));
// (r - 1 + C1 gamma)/gamma^2 = C2 + h gamma^(1/2) + O(gamma), whose gamma^(1/2) term two values of
// gamma a factor 4 apart eliminate (Richardson). Tolerances: the neglected next order at these
// gamma (1e-6 of C1 at gamma = 1e-6; about 1e-4 for C2 at gamma = 1e-4), far above the ODE's
// error of ~1e-13 in r.
TEST(ViscoelasticRestitution, ContactOdeReproducesThePublishedCoefficients) {
  const double g = 1e-6;
  const double c1 = (1.0 - viscoelastic_restitution_exact(g)) / g;
  EXPECT_NEAR(c1, published_c1, 2e-5);

  auto c2_estimate = [&](double gamma) {
    return (viscoelastic_restitution_exact(gamma) - 1.0 + viscoelastic_c1() * gamma) / (gamma * gamma);
  };
  const double g1 = 1e-4;
  const double c2 = 2.0 * c2_estimate(g1) - c2_estimate(4.0 * g1);
  EXPECT_NEAR(c2, published_c2, 5e-4);
}

// The second-order series misses the next term, which comes from the end of the contact at
// vanishing force: between x + gamma x' = 0 and x = 0 the force would be attractive, over a
// compression x <= gamma, and would slow the separation by int_0^gamma sqrt(x) (gamma - x) dx =
// (4/15) gamma^(5/2) (derived). So (exact - series)/gamma^(5/2) = 4/15 + O(gamma^(1/2)); the
// Richardson combination of gamma and 4 gamma removes the O(gamma^(1/2)) term, leaving O(gamma)
// (about 0.005 at gamma = 1e-3).
TEST(ViscoelasticRestitution, SeriesAgreesWithTheContactOdeToItsOrder) {
  auto scaled_error = [](double gamma) {
    return (viscoelastic_restitution_exact(gamma) - viscoelastic_restitution_series(gamma)) / std::pow(gamma, 2.5);
  };
  for (double g : {1e-3, 4e-3, 1.6e-2, 6.4e-2}) {
    const double bound = 0.3 * std::pow(g, 2.5);
    EXPECT_LE(std::abs(viscoelastic_restitution_exact(g) - viscoelastic_restitution_series(g)), bound) << g;
  }
  const double g = 1e-3;
  EXPECT_NEAR(2.0 * scaled_error(g) - scaled_error(4.0 * g), 4.0 / 15.0, 0.01);
}

TEST(ViscoelasticRestitution, ElasticLimit) {
  EXPECT_EQ(viscoelastic_restitution_exact(0.0), 1.0);
  EXPECT_EQ(viscoelastic_restitution_table()(0.0), 1.0);
  for (double g : {1e-4, 1e-6, 1e-8}) {
    EXPECT_LT(viscoelastic_restitution_exact(g), 1.0) << g;
    // 1 - r = C1 gamma to within the second-order term (and the ODE's ~1e-13).
    EXPECT_NEAR(1.0 - viscoelastic_restitution_exact(g), viscoelastic_c1() * g, 1.1 * viscoelastic_c2() * g * g + 1e-12)
        << g;
    EXPECT_NEAR(viscoelastic_restitution_table()(g), viscoelastic_restitution_exact(g), 1e-12) << g;
  }
}

TEST(ViscoelasticRestitution, DecreasesWithImpactSpeed) {
  const auto& table = viscoelastic_restitution_table();
  double previous_exact = 1.0, previous_table = 1.0;
  for (int k = 0; k <= 400; ++k) {
    const double g = 1e-6 * std::pow(10.0, 9.0 * k / 400.0);  // 1e-6 .. 1e3, and beyond the table
    const double exact = viscoelastic_restitution_exact(std::min(g, 1e3));
    const double tabulated = table(g);
    EXPECT_LT(exact, previous_exact) << g;
    EXPECT_LT(tabulated, previous_table) << g;
    EXPECT_GT(tabulated, 0.0) << g;
    previous_exact = exact;
    previous_table = tabulated;
  }
  EXPECT_LT(table(1e4), table(2e3));
}

// The integration converges: a 1000 times looser step tolerance moves r by less than 1e-8.
TEST(ViscoelasticRestitution, ContactOdeConvergesWithTheTolerance) {
  for (double g : {1e-3, 0.1, 1.0, 30.0}) {
    EXPECT_NEAR(viscoelastic_restitution_exact(g, 1e-10), viscoelastic_restitution_exact(g, 1e-13), 1e-8) << g;
  }
}

// Between the nodes the interpolation keeps the ODE's accuracy: 2049 nodes give about 1e-12 (four-
// point Lagrange, error ~ h^4); 1e-11 allows for the ODE's own error. A coarser table is measurably
// worse, which shows the check sees the interpolation.
TEST(ViscoelasticRestitution, TableInterpolatesTheContactOde) {
  const auto& table = viscoelastic_restitution_table();
  const ViscoelasticRestitutionTable coarse(65);
  double worst = 0.0, worst_coarse = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double u = 31.6 * std::pow((k + 0.37) / 500.0, 2.0);
    const double g = std::min(u * u, 1e3);
    const double exact = viscoelastic_restitution_exact(g);
    worst = std::max(worst, std::abs(table(g) - exact));
    worst_coarse = std::max(worst_coarse, std::abs(coarse(g) - exact));
  }
  EXPECT_LT(worst, 1e-11);
  EXPECT_GT(worst_coarse, 1e3 * worst);
}

// Beyond gamma_max the overdamped asymptote r ~ gamma^(-5/3) takes over continuously; the ODE's
// own slope at the end of the table is that exponent.
TEST(ViscoelasticRestitution, StrongDampingAsymptote) {
  const double gmax = ViscoelasticRestitutionTable::gamma_max;
  const double slope =
      std::log(viscoelastic_restitution_exact(gmax) / viscoelastic_restitution_exact(gmax / 2.0)) / std::log(2.0);
  EXPECT_NEAR(slope, -5.0 / 3.0, 0.02);
  const auto& table = viscoelastic_restitution_table();
  EXPECT_NEAR(table(gmax * (1.0 + 1e-9)) / table(gmax * (1.0 - 1e-9)), 1.0, 1e-8);
}

}  // namespace
}  // namespace haff::theory::closed_form
