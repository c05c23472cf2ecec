#include <gtest/gtest.h>

#include <cmath>

#include "md/edmd/predict.hpp"

namespace haff::md {
namespace {

TEST(ContactTime, HeadOn) {
  // j at distance 3 approaching at relative speed 2: the gap of 2 (sigma = 1) closes at t = 1.
  EXPECT_DOUBLE_EQ((contact_time<3>({3, 0, 0}, {-2, 0, 0}, 1.0)), 1.0);
  EXPECT_DOUBLE_EQ((contact_time<2>({0, 3}, {0, -2}, 1.0)), 1.0);
}

TEST(ContactTime, OffCentre) {
  // Impact parameter 0.6 along y: contact when x = -sqrt(1 - 0.36) = -0.8, i.e. after 5 - 0.8.
  EXPECT_NEAR((contact_time<3>({5, 0.6, 0}, {-1, 0, 0}, 1.0)), 4.2, 1e-14);
}

TEST(ContactTime, MissSeparatingAndTouching) {
  EXPECT_EQ((contact_time<3>({5, 1.2, 0}, {-1, 0, 0}, 1.0)), never);  // impact parameter > sigma
  EXPECT_EQ((contact_time<3>({2, 0, 0}, {1, 0, 0}, 1.0)), never);     // separating
  EXPECT_EQ((contact_time<3>({1, 0, 0}, {0, 1, 0}, 1.0)), never);     // at contact, tangent (b = 0)
  EXPECT_EQ((contact_time<3>({1, 0, 0}, {1e-3, 0, 0}, 1.0)), never);  // at contact, separating
}

TEST(ContactTime, OverlapByRoundOffCollidesNowOnlyWhenApproaching) {
  const double in = 1.0 - 1e-15;
  EXPECT_EQ((contact_time<3>({in, 0, 0}, {-1, 0, 0}, 1.0)), 0.0);
  EXPECT_EQ((contact_time<3>({in, 0, 0}, {1, 0, 0}, 1.0)), never);
}

TEST(ContactTime, BoundedVersionAgreesBelowTheLimit) {
  const Vec<3> r{5, 0.6, 0.1}, v{-1, 0.05, 0};
  const double t = contact_time<3>(r, v, 1.0);
  EXPECT_EQ((contact_time_before<3>(r, v, 1.0, t + 1.0)), t);
  EXPECT_EQ((contact_time_before<3>(r, v, 1.0, 0.5 * t)), never);
}

}  // namespace
}  // namespace haff::md
