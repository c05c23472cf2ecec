#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "md/init/initial_state.hpp"

namespace haff::md {
namespace {

template <int D>
double min_distance(const Box<D>& box, const std::vector<Vec<D>>& x) {
  double m2 = 1e300;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      double d2 = 0;
      for (int k = 0; k < D; ++k) {
        const double d = box.minimum_image(x[i][k] - x[j][k], k);
        d2 += d * d;
      }
      m2 = std::min(m2, d2);
    }
  return std::sqrt(m2);
}

TEST(RandomPlacement, NoOverlapsInsideTheBox) {
  const auto box = cubic_box_for_density<3>(800, 0.5);  // phi = 0.26
  const auto x = random_placement<3>(box, 800, 1.0, 3, 0);
  EXPECT_GE(min_distance<3>(box, x), 1.0);
  for (const auto& p : x)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], 0.0);
      EXPECT_LT(p[k], box.edge[k]);
    }
  const auto box2 = cubic_box_for_density<2>(500, 0.5);
  EXPECT_GE(min_distance<2>(box2, random_placement<2>(box2, 500, 1.0, 3, 0)), 1.0);
}

TEST(RandomPlacement, TinySpheresInABigBoxNeedOnlyAGridOfAboutNCells) {
  // Diameter 0.05 at n = 0.02: a grid of sigma-sized cells would have 3x10^10 cells. The grid's
  // edge is also at least the mean spacing, so this places 10^5 spheres at once; the positions
  // must still respect the diameter (checked on a smaller system, the O(N^2) check).
  const auto big = cubic_box_for_density<3>(100000, 0.02);
  EXPECT_EQ(random_placement<3>(big, 100000, 0.05, 1, 0).size(), 100000u);
  const auto box = cubic_box_for_density<3>(600, 2.0);  // sigma 0.5 below the mean spacing 0.79
  EXPECT_GE(min_distance<3>(box, random_placement<3>(box, 600, 0.5, 4, 0)), 0.5);
}
TEST(RandomPlacement, RefusesTooDenseWithAClearError) {
  const double n = number_density_for_packing_fraction<3>(0.45, 1.0);
  const auto box = cubic_box_for_density<3>(1000, n);
  try {
    (void)random_placement<3>(box, 1000, 1.0, 1, 0);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lattice"), std::string::npos) << e.what();
  }
}

TEST(LatticePlacement, DenseAndNoOverlaps) {
  const double n = number_density_for_packing_fraction<3>(0.5, 1.0);
  const auto box = cubic_box_for_density<3>(1000, n);
  const auto x = lattice_placement<3>(box, 1000, 1.0, 1, 0);
  ASSERT_EQ(x.size(), 1000u);
  EXPECT_GE(min_distance<3>(box, x), 1.0);
  const double n2 = number_density_for_packing_fraction<2>(0.6, 1.0);
  const auto box2 = cubic_box_for_density<2>(500, n2);
  EXPECT_GE(min_distance<2>(box2, lattice_placement<2>(box2, 500, 1.0, 1, 0)), 1.0);
  EXPECT_THROW(lattice_placement<3>(cubic_box_for_density<3>(1000, 1.5), 1000, 1.0, 1, 0), std::invalid_argument);
}

// The exact sum of each component is zero: the components are integers times a power of two, so
// summing them in long double (64-bit mantissa) with |sum| bounded well below 2^64 units is exact.
TEST(DrawVelocities, ZeroMomentumExactlyAndTemperatureT0) {
  for (auto dist : {VelocityDistribution::gaussian, VelocityDistribution::uniform}) {
    const auto v = draw_velocities<3>(10001, dist, 2.5, 1.0, 11, 4);
    for (int k = 0; k < 3; ++k) {
      long double s = 0;
      for (const auto& vi : v) s += vi[k];
      EXPECT_EQ(s, 0.0L);
    }
    double m2 = 0;
    for (const auto& vi : v) m2 += vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2];
    // Grid rounding changes each component by < 2^-41 sqrt(T0): T is T0 to ~1e-12.
    EXPECT_NEAR(m2 / (3.0 * 10001), 2.5, 2.5e-11);
  }
}

TEST(DrawVelocities, DependsOnSeedAndRealisationOnly) {
  const auto a = draw_velocities<2>(100, VelocityDistribution::gaussian, 1.0, 1.0, 5, 1);
  const auto b = draw_velocities<2>(100, VelocityDistribution::gaussian, 1.0, 1.0, 5, 1);
  const auto c = draw_velocities<2>(100, VelocityDistribution::gaussian, 1.0, 1.0, 5, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace haff::md
