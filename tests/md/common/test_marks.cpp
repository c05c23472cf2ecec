// Run-loop marks shared by the EDMD engine and DSMC (md/common/marks.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/marks.hpp"

namespace haff::md {
namespace {

// The tau a view reports after c collisions among n particles (View::tau()).
double tau_after(std::uint64_t c, std::size_t n) {
  return 2.0 * static_cast<double>(c) / static_cast<double>(n);
}

TEST(Marks, CollisionsForTauIsTheFirstCountReachingTau) {
  // Over many N and tau, including values where tau * N / 2 rounds across an integer, the count
  // reaches tau and one collision fewer does not: a sample at tau sees tau() >= tau, exactly once.
  for (std::size_t n : {1u, 3u, 7u, 500u, 4000u, 100000u, 500000u, 2000000u})
    for (int k = 1; k <= 4000; ++k) {
      const double tau = 0.1 * k;  // not exactly representable: the rounding case
      const std::uint64_t c = collisions_for_tau(tau, n);
      ASSERT_GE(tau_after(c, n), tau) << "n = " << n << ", tau = " << tau;
      ASSERT_LT(tau_after(c - 1, n), tau) << "n = " << n << ", tau = " << tau;
    }
  EXPECT_EQ(collisions_for_tau(0.0, 100), 0u);
  EXPECT_EQ(collisions_for_tau(-1.0, 100), 0u);
  EXPECT_EQ(collisions_for_tau(std::numeric_limits<double>::infinity(), 100), RunMarks::no_collision_mark);
}

TEST(Marks, StopReasonOfTheCollisionCount) {
  StopReason reason{};
  const StopCondition at_tau = StopCondition::at_tau(10.0);  // 500 collisions for N = 100
  EXPECT_FALSE(stops_at_collisions(at_tau, 499, 100, reason));
  EXPECT_TRUE(stops_at_collisions(at_tau, 500, 100, reason));
  EXPECT_EQ(reason, StopReason::tau);
  const StopCondition at_count = StopCondition::at_collisions(42);
  EXPECT_FALSE(stops_at_collisions(at_count, 41, 100, reason));
  EXPECT_TRUE(stops_at_collisions(at_count, 42, 100, reason));
  EXPECT_EQ(reason, StopReason::collisions);
}

TEST(Marks, NextMarksWithoutObserversAreTheStopAndTheAction) {
  const std::vector<Observer<3>*> none;
  StopCondition stop = StopCondition::at_tau(4.0);
  stop.time = 50.0;
  RunMarks m = next_marks(stop, none, 1000, 20.0);
  EXPECT_EQ(m.time, 20.0);  // the thermostat's action comes first
  EXPECT_EQ(m.collisions, 2000u);
  m = next_marks(stop, none, 1000, std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.time, 50.0);
}

}  // namespace
}  // namespace haff::md
