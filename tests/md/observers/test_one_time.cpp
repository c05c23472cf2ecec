// One-time recorders against values computed by hand on small states.
#include <gtest/gtest.h>

#include <cmath>

#include "md/observers/clock_readings.hpp"
#include "md/observers/collision_rate.hpp"
#include "md/observers/granular_temperature.hpp"
#include "md/observers/kinetic_energy.hpp"
#include "md/observers/velocity_histogram.hpp"
#include "md/observers/velocity_moments.hpp"
#include "tests/md/observers/fake_state.hpp"

namespace haff::md {
namespace {

using testing::FakeState;

// Three particles with mean velocity V = (0, 0, 1): relative velocities (1, 0, -1), (-1, 2, -1),
// (0, -2, 2) with |c|^2 = 2, 6, 8.
FakeState<3> three_particles(double mass = 1.0) {
  FakeState<3> s;
  s.mass = mass;
  s.add({1, 1, 1}, {1, 0, 0}, 0);
  s.add({3, 3, 3}, {-1, 2, 0}, 1);
  s.add({6, 6, 6}, {0, -2, 3}, 2);
  return s;
}

TEST(TemperatureRecorder, IsCentreOfMassFrameTemperature) {
  TemperatureRecorder<3> rec(Clock::tau, {0.0});
  rec.sample(three_particles(2.0).view(), Clock::tau);
  // T = m <|c|^2> / d = 2 (16/3) / 3.
  EXPECT_DOUBLE_EQ(rec.at(0)[0], 32.0 / 9.0);
}

TEST(KineticEnergyRecorder, IsLabFrameTotal) {
  KineticEnergyRecorder<3> rec(Clock::tau, {0.0});
  rec.sample(three_particles().view(), Clock::tau);
  EXPECT_DOUBLE_EQ(rec.at(0)[0], 0.5 * (1.0 + 5.0 + 13.0));
}

TEST(VelocityMomentsRecorder, MomentsAndSonineCoefficient) {
  VelocityMomentsRecorder<3> rec(Clock::tau, {0.0});
  rec.sample(three_particles().view(), Clock::tau);
  EXPECT_DOUBLE_EQ(rec.at(0)[0], 16.0 / 3.0);
  EXPECT_DOUBLE_EQ(rec.at(0)[1], (4.0 + 36.0 + 64.0) / 3.0);
  // a2 = 3/5 (104/3) / (16/3)^2 - 1 = -0.26875.
  EXPECT_NEAR(rec.at(0)[2], -0.26875, 1e-15);
}

TEST(VelocityMomentsRecorder, SonineCoefficientOfTwoDimensionalRing) {
  // All speeds equal (a ring): <c^4> = <c^2>^2, so a2 = d/(d+2) - 1 = -1/2 in 2D.
  FakeState<2> s;
  s.add({1, 1}, {1, 0}, 0);
  s.add({3, 3}, {-1, 0}, 1);
  s.add({5, 5}, {0, 1}, 2);
  s.add({7, 7}, {0, -1}, 3);
  VelocityMomentsRecorder<2> rec(Clock::tau, {0.0});
  rec.sample(s.view(), Clock::tau);
  EXPECT_DOUBLE_EQ(rec.at(0)[2], -0.5);
}

TEST(OneTimeRecorder, SchedulesItsPointsAndRecordsTheOtherClock) {
  FakeState<3> s = three_particles();
  TimeRecorder<3> time(Clock::tau, {0.0, 1.0, 2.0});
  TauRecorder<3> tau(Clock::time, {0.0, 0.5});
  CollisionCountRecorder<3> count(Clock::tau, {0.0, 1.0, 2.0});
  EXPECT_EQ(time.next_tau(), 0.0);
  EXPECT_TRUE(std::isinf(time.next_time()));
  EXPECT_EQ(tau.next_time(), 0.0);
  EXPECT_TRUE(std::isinf(tau.next_tau()));
  s.time = 0.7;
  s.counters.collisions = 3;  // tau = 2 * 3 / 3 = 2
  time.sample(s.view(), Clock::tau);
  count.sample(s.view(), Clock::tau);
  tau.sample(s.view(), Clock::time);
  EXPECT_EQ(time.next_tau(), 1.0);
  EXPECT_EQ(time.at(0)[0], 0.7);
  EXPECT_EQ(count.at(0)[0], 3.0);
  EXPECT_EQ(tau.at(0)[0], 2.0);
  const auto r = time.records();
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].values.size(), 3u);
  EXPECT_EQ(r[0].other_clock[0], 0.7);                                    // t at the tau sample
  EXPECT_TRUE(std::isnan(r[0].values[1]) && std::isnan(r[0].values[2]));  // never reached
  EXPECT_EQ(tau.records()[0].other_clock[0], 2.0);                        // tau at the t sample
  EXPECT_THROW(TimeRecorder<3>(Clock::tau, {1.0, 1.0}), std::invalid_argument);
}

TEST(CollisionRateRecorder, CountsPerParticleOverTheIntervalSinceThePreviousSample) {
  FakeState<3> s = three_particles();
  s.add({8, 8, 8}, {0, 0, 1}, 3);  // N = 4
  CollisionRateRecorder<3> rec(Clock::time, {0.0, 2.0, 3.0});
  rec.sample(s.view(), Clock::time);
  EXPECT_TRUE(std::isnan(rec.at(0)[0]));  // no time elapsed since production began
  s.time = 2.0;
  s.counters.collisions = 10;
  rec.sample(s.view(), Clock::time);
  EXPECT_DOUBLE_EQ(rec.at(1)[0], 2.0 * 10 / (4 * 2.0));
  s.time = 3.0;
  s.counters.collisions = 16;
  rec.sample(s.view(), Clock::time);
  EXPECT_DOUBLE_EQ(rec.at(2)[0], 2.0 * 6 / (4 * 1.0));
}

// Four disks with zero mean velocity; components -1.5, -1.2, -0.5, -0.3, 0.3, 0.5, 1.2, 1.5 and
// speeds |(0.5, 1.5)| = 1.58 (twice), |(1.2, 0.3)| = 1.24 (twice).
FakeState<2> four_disks(double scale = 1.0) {
  FakeState<2> s;
  s.add({1, 1}, {0.5 * scale, -1.5 * scale}, 0);
  s.add({3, 3}, {-0.5 * scale, 1.5 * scale}, 1);
  s.add({5, 5}, {1.2 * scale, 0.3 * scale}, 2);
  s.add({7, 7}, {-1.2 * scale, -0.3 * scale}, 3);
  return s;
}

TEST(VelocityHistogramRecorder, ComponentsAndSpeedsAsDensities) {
  HistogramShape shape{.bins = 4, .range = 2.0, .scaled = false, .components = true, .speeds = true};
  VelocityHistogramRecorder<2> rec(Clock::tau, {0.0}, shape);
  rec.sample(four_disks().view(), Clock::tau);
  const auto r = rec.records();
  ASSERT_EQ(r.size(), 2u);
  // Components: two per unit bin of [-2, 2), density 2 / (8 values * width 1).
  EXPECT_EQ(r[0].values, (std::vector<double>{0.25, 0.25, 0.25, 0.25}));
  // Speeds over [0, 2) in bins of 0.5: two in [1, 1.5), two in [1.5, 2): 2 / (4 * 0.5).
  EXPECT_EQ(r[1].values, (std::vector<double>{0.0, 0.0, 1.0, 1.0}));
  EXPECT_EQ(shape.edges(true), (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(shape.edges(false), (std::vector<double>{-2.0, -1.0, 0.0, 1.0, 2.0}));
}

TEST(VelocityHistogramRecorder, ValuesOutsideTheRangeCountInTheTotalOnly) {
  HistogramShape shape{.bins = 2, .range = 1.0, .scaled = false, .components = true, .speeds = false};
  VelocityHistogramRecorder<2> rec(Clock::tau, {0.0}, shape);
  rec.sample(four_disks().view(), Clock::tau);
  // Inside [-1, 1): -0.5, -0.3 and 0.3, 0.5: two per bin of width 1 out of 8 values.
  EXPECT_EQ(rec.records().at(0).values, (std::vector<double>{0.25, 0.25}));
}

TEST(VelocityHistogramRecorder, ScaledHistogramsDoNotDependOnTheTemperature) {
  HistogramShape shape{.bins = 10, .range = 3.0, .scaled = true, .components = true, .speeds = true};
  VelocityHistogramRecorder<2> cold(Clock::tau, {0.0}, shape), hot(Clock::tau, {0.0}, shape);
  cold.sample(four_disks(1.0).view(), Clock::tau);
  hot.sample(four_disks(4.0).view(), Clock::tau);
  EXPECT_EQ(cold.records(), hot.records());
  // And scaling divides by sqrt(T/m): T = (2.5 + 2.5 + 1.53 + 1.53) / 8, so the speed 1.58 lands
  // at 1.58 / sqrt(T) = 1.76 in bin [1.5, 1.8).
  const double T = (2.5 + 2.5 + 1.53 + 1.53) / 8.0;
  const auto j = static_cast<std::size_t>(std::sqrt(2.5) / std::sqrt(T) / 0.3);
  EXPECT_EQ(j, 5u);
  EXPECT_GT(cold.records()[1].values[j], 0.0);
}

}  // namespace
}  // namespace haff::md
