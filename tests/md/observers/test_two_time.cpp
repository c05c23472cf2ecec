// Two-time recorders: the schedule of waiting times and lags, the values against hand
// computations, identity-keyed captures across a reordering of memory, bounded memory.
#include <gtest/gtest.h>

#include <cmath>

#include "md/observers/mean_square_displacement.hpp"
#include "md/observers/velocity_autocorrelation.hpp"
#include "tests/md/observers/fake_state.hpp"

namespace haff::md {
namespace {

using testing::FakeState;

TEST(VelocityAutocorrelationRecorder, HandComputedValuesWithParticlesReordered) {
  FakeState<2> s;
  // At w = 0, memory order = identity order, V = 0, C(w, w) = (5 + 5) / 2 = 5.
  s.add({1, 1}, {1, 2}, 0);
  s.add({5, 5}, {-1, -2}, 1);
  VelocityAutocorrelationRecorder<2> rec(Clock::time, {0.0}, {0.0, 0.5});
  EXPECT_EQ(rec.next_time(), 0.0);
  rec.sample(s.view(), Clock::time);
  EXPECT_EQ(rec.next_time(), 0.5);
  // At 0.5 the engine has swapped the particles in memory. Velocities: id 1 -> (0, -1),
  // id 0 -> (2, 1); V = (1, 0), so c_1 = (-1, -1), c_0 = (1, 1);
  // C = [(1, 2).(1, 1) + (-1, -2).(-1, -1)] / 2 = 3.
  s.clear();
  s.time = 0.5;
  s.add({5, 5}, {0, -1}, 1);
  s.add({1, 1}, {2, 1}, 0);
  rec.sample(s.view(), Clock::time);
  EXPECT_TRUE(std::isinf(rec.next_time()));
  const auto r = rec.records();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].values, (std::vector<double>{5.0, 3.0}));  // C(0, 0), C(0, 0.5)
  EXPECT_EQ(r[1].values, (std::vector<double>{1.0, 0.6}));  // Cbar
  EXPECT_EQ(rec.open_captures(), 0u);                       // the capture is dropped after its last lag
}

TEST(VelocityAutocorrelationRecorder, NormalisesWithoutALagZero) {
  FakeState<2> s;
  s.add({1, 1}, {1, 2}, 0);
  s.add({5, 5}, {-1, -2}, 1);
  VelocityAutocorrelationRecorder<2> rec(Clock::tau, {0.0}, {1.0});
  rec.sample(s.view(), Clock::tau);  // the capture at w = 0 only
  EXPECT_EQ(rec.next_tau(), 1.0);
  for (auto& b : s.blocks)
    for (double& v : b.hot.v) v *= -0.5;
  rec.sample(s.view(), Clock::tau);
  EXPECT_EQ(rec.records()[0].values, (std::vector<double>{-2.5}));
  EXPECT_EQ(rec.records()[1].values, (std::vector<double>{-0.5}));
}

TEST(TwoTimeRecorder, MergesWaitingTimesAndLagsIntoOneScheduleAndLeavesUnreachedPairsNaN) {
  VelocityAutocorrelationRecorder<2> rec(Clock::tau, {0.0, 1.0}, {0.0, 0.5, 1.0});
  // Points: 0 (capture 0, pair (0,0)), 0.5 (0,1), 1 (capture 1, pairs (0,2), (1,0)), 1.5 (1,1), 2 (1,2).
  FakeState<2> s;
  s.add({1, 1}, {1, 0}, 0);
  s.add({5, 5}, {-1, 0}, 1);
  std::vector<double> seen;
  while (rec.next_tau() <= 1.5) {
    seen.push_back(rec.next_tau());
    rec.sample(s.view(), Clock::tau);
    if (seen.size() == 3) {
      EXPECT_EQ(rec.open_captures(), 1u);  // w = 0 has had all its lags, w = 1 is open
    }
  }
  EXPECT_EQ(seen, (std::vector<double>{0.0, 0.5, 1.0, 1.5}));
  EXPECT_EQ(rec.next_tau(), 2.0);
  const auto C = rec.records()[0].values;  // [w][lag]
  ASSERT_EQ(C.size(), 6u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(C[k], 1.0) << k;
  EXPECT_TRUE(std::isnan(C[5]));  // w = 1, lag 1: after the end of this run
}

TEST(MeanSquareDisplacementRecorder, UnwrappedDisplacementsInTheCentreOfMassFrame) {
  FakeState<2> s;
  s.add({1, 1}, {0, 0}, 0);
  s.add({5, 5}, {0, 0}, 1);
  MeanSquareDisplacementRecorder<2> rec(Clock::time, {0.0}, {0.0, 2.0});
  rec.sample(s.view(), Clock::time);
  // Later, memory swapped: id 0 at x = 9 one image to the left (unwrapped -1): d0 = (-2, 0);
  // id 1 at (5, 8): d1 = (0, 3). Mean (-1, 1.5); (4 + 9)/2 - (1 + 2.25) = 3.25.
  s.clear();
  s.time = 2.0;
  s.add({5, 8}, {0, 0}, 1);
  s.add({9, 1}, {0, 0}, 0, {-1, 0});
  rec.sample(s.view(), Clock::time);
  EXPECT_EQ(rec.records()[0].values, (std::vector<double>{0.0, 3.25}));
}

}  // namespace
}  // namespace haff::md
