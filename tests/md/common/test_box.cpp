#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "md/common/box.hpp"

namespace haff::md {
namespace {

TEST(Box, CubicBoxHasRequestedDensity) {
  const auto box = cubic_box_for_density<3>(500000, 0.02);
  EXPECT_NEAR(box.edge[0], std::cbrt(500000 / 0.02), 1e-9);
  EXPECT_NEAR(500000 / box.volume(), 0.02, 1e-15);
  const auto square = cubic_box_for_density<2>(100, 0.25);
  EXPECT_DOUBLE_EQ(square.edge[1], 20.0);
}

TEST(Box, WrapFoldsIntoHalfOpenInterval) {
  Box<3> box{{10.0, 10.0, 10.0}};
  EXPECT_DOUBLE_EQ(box.wrap(10.5, 0), 0.5);
  EXPECT_DOUBLE_EQ(box.wrap(-0.5, 1), 9.5);
  EXPECT_DOUBLE_EQ(box.wrap(3.0, 2), 3.0);
  // -1e-17 + 10 rounds to 10 exactly; the result must still lie in [0, L).
  const double w = box.wrap(-1e-17, 0);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, 10.0);
}

TEST(Box, MinimumImage) {
  Box<2> box{{8.0, 4.0}};
  EXPECT_DOUBLE_EQ(box.minimum_image(5.0, 0), -3.0);
  EXPECT_DOUBLE_EQ(box.minimum_image(-3.0, 1), 1.0);
  EXPECT_DOUBLE_EQ(box.minimum_image(1.0, 1), 1.0);
}

TEST(Box, RejectsBadInput) {
  EXPECT_THROW(cubic_box_for_density<3>(0, 0.02), std::invalid_argument);
  EXPECT_THROW(cubic_box_for_density<3>(10, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace haff::md
