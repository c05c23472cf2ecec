// The pressure recorder: a single collision computed by hand, elastic and inelastic.
#include <gtest/gtest.h>

#include <cmath>

#include "md/edmd/instances.hpp"
#include "md/observers/pressure.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md {
namespace {

// Two spheres on the x axis, 2 apart, approaching at relative speed 2 in a box of edge 10:
// contact (distance 1) at t = 0.5; the next contact, through the boundary, at t = 4.5.
Engine<3, ConstantRestitution> head_on(double r) {
  return Engine<3, ConstantRestitution>(testing::two_particles<3>({4, 5, 5}, {1, 0, 0}, {6, 5, 5}, {-1, 0, 0}),
                                        ConstantRestitution(r));
}

TEST(PressureRecorder, OneElasticCollision) {
  auto e = head_on(1.0);
  PressureRecorder<3> rec(Clock::time, {0.0, 1.0, 2.0});
  rec.start(e.view());
  e.add_observer(rec);
  e.run(StopCondition::at_time(2.0));
  ASSERT_EQ(e.counters().collisions, 1u);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isnan(rec.at(0)[k]));  // no time elapsed at t = 0
  // [0, 1]: J_1 = m dv_1 = (-2, 0, 0), r_12 = (-1, 0, 0), so J . r = 2; V = 1000, d = 3:
  // collisional 2 / 3000. T = m (1 + 1) / (3 * 2) = 1/3 throughout; kinetic n T = 2/1000 / 3.
  const double kinetic = 0.002 / 3.0, collisional = 2.0 / 3000.0;
  EXPECT_NEAR(rec.at(1)[1], kinetic, 1e-17);
  EXPECT_NEAR(rec.at(1)[2], collisional, 1e-17);
  EXPECT_NEAR(rec.at(1)[0], kinetic + collisional, 1e-17);
  EXPECT_NEAR(rec.at(1)[3], 2.0, 1e-13);
  // [1, 2]: no collision, only the kinetic part.
  EXPECT_NEAR(rec.at(2)[0], kinetic, 1e-17);
  EXPECT_EQ(rec.at(2)[2], 0.0);
  EXPECT_EQ(rec.at(2)[3], 1.0);
}

TEST(PressureRecorder, OneInelasticCollisionIntegratesTheTemperature) {
  auto e = head_on(0.5);
  PressureRecorder<3> rec(Clock::time, {1.0});
  rec.start(e.view());
  e.add_observer(rec);
  e.run(StopCondition::at_time(1.0));
  // Eq. (1) with r = 1/2: v_1' = (-1/2, 0, 0), v_2' = (1/2, 0, 0); J_1 . r_12 = 1.5. T = 1/3 for
  // t < 1/2 and (1/4 + 1/4) / 6 = 1/12 after: <T> over [0, 1] = 5/24.
  EXPECT_NEAR(rec.at(0)[1], 0.002 * 5.0 / 24.0, 1e-17);
  EXPECT_NEAR(rec.at(0)[2], 1.5 / 3000.0, 1e-17);
  EXPECT_NEAR(rec.at(0)[3], 1.0 + (1.5 / 3000.0) / (0.002 * 5.0 / 24.0), 1e-13);
}

TEST(PressureRecorder, RefusesToMeasureWithoutAStart) {
  auto e = head_on(1.0);
  PressureRecorder<3> rec(Clock::time, {1.0});
  e.add_observer(rec);
  EXPECT_THROW(e.run(StopCondition::at_time(1.0)), std::logic_error);
}

}  // namespace
}  // namespace haff::md
