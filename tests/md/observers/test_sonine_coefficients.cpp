// The Sonine-coefficient recorder against values computed by hand on small states, and a
// Maxwellian sample.
#include <gtest/gtest.h>

#include <cstdint>

#include "md/init/velocities.hpp"
#include "md/observers/sonine_coefficients.hpp"
#include "tests/md/observers/fake_state.hpp"

namespace haff::md {
namespace {

using testing::FakeState;

TEST(SonineCoefficientsRecorder, CoefficientsByHand) {
  SonineCoefficientsRecorder<3> rec(Clock::tau, {0.0});
  // Relative velocities (1, 0, -1), (-1, 2, -1), (0, -2, 2): |c|^2 = 2, 6, 8 (test_one_time.cpp).
  FakeState<3> three;
  three.add({1, 1, 1}, {1, 0, 0}, 0);
  three.add({3, 3, 3}, {-1, 2, 0}, 1);
  three.add({6, 6, 6}, {0, -2, 3}, 2);
  rec.sample(three.view(), Clock::tau);
  // <c^6> = (8 + 216 + 512)/3 against <c^2>^3 = (16/3)^3: a3 = 1 + 3 a2 - 9/35 * 207/128.
  EXPECT_NEAR(rec.at(0)[0], -0.26875, 1e-15);
  EXPECT_NEAR(rec.at(0)[1], 1.0 - 3.0 * 0.26875 - 9.0 / 35.0 * 207.0 / 128.0, 1e-15);
  // A ring (all speeds equal) in 2D: a2 = 1/2 - 1, a3 = 1 + 3 a2 - 4/24.
  FakeState<2> ring;
  ring.add({1, 1}, {1, 0}, 0);
  ring.add({3, 3}, {-1, 0}, 1);
  ring.add({5, 5}, {0, 1}, 2);
  ring.add({7, 7}, {0, -1}, 3);
  SonineCoefficientsRecorder<2> rec2(Clock::tau, {0.0});
  rec2.sample(ring.view(), Clock::tau);
  EXPECT_DOUBLE_EQ(rec2.at(0)[0], -0.5);
  EXPECT_NEAR(rec2.at(0)[1], -2.0 / 3.0, 1e-15);
}

TEST(SonineCoefficientsRecorder, VanishForAMaxwellian) {
  // 2 10^5 Gaussian velocities (fixed seed): a2 and a3 are zero up to sampling noise. The
  // standard errors are sqrt(var/N) with var(3/5 x^2) = 3.2 and var(9/35 x^3) = 11 for
  // x = c^2/<c^2> of a 3D Maxwellian: 0.004 and 0.008; the tolerance is 5 of them.
  const auto v = draw_velocities<3>(200000, VelocityDistribution::gaussian, 1.0, 1.0, 7, 0);
  FakeState<3> s;
  for (std::size_t i = 0; i < v.size(); ++i) s.add({0, 0, 0}, v[i], static_cast<std::uint32_t>(i));
  SonineCoefficientsRecorder<3> rec(Clock::tau, {0.0});
  rec.sample(s.view(), Clock::tau);
  EXPECT_NEAR(rec.at(0)[0], 0.0, 0.02);
  EXPECT_NEAR(rec.at(0)[1], 0.0, 0.04);
}

}  // namespace
}  // namespace haff::md
