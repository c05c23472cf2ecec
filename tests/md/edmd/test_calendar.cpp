#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

#include "md/edmd/calendar.hpp"

namespace haff::md {
namespace {

// Random inserts, updates, removes and pops against an ordered set of (time, index): the calendar
// must pop exactly the set's order, ties by index, through many window rollovers.
TEST(CalendarQueue, MatchesOrderedSetUnderRandomOperations) {
  constexpr std::uint32_t n = 2000;
  CalendarQueue q(n);
  q.reset(0.0, 0.01);
  std::set<std::pair<double, std::uint32_t>> ref;
  std::vector<double> key(n, -1.0);
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> wait(1.0);
  double now = 0.0;
  auto put = [&](std::uint32_t i, double t) {
    if (key[i] >= 0.0) ref.erase({key[i], i});
    key[i] = t;
    ref.insert({t, i});
    q.update(i, t);
  };
  for (std::uint32_t i = 0; i < n; ++i) put(i, wait(rng));
  for (int step = 0; step < 300000; ++step) {
    const auto op = rng() % 10;
    if (op < 6) {
      ASSERT_EQ(q.size(), ref.size());
      if (ref.empty()) continue;
      const std::uint32_t top = q.top();
      ASSERT_EQ(top, ref.begin()->second) << "step " << step;
      now = ref.begin()->first;
      ref.erase(ref.begin());
      key[top] = -1.0;
      q.pop();
      // Reinsert: sometimes at exactly the current time (a tie), sometimes far ahead (overflow).
      const auto r = rng() % 16;
      put(top, r == 0 ? now : r == 1 ? now + 1000.0 * wait(rng) : now + wait(rng));
    } else if (op < 9) {
      const auto i = static_cast<std::uint32_t>(rng() % n);
      put(i, now + (rng() % 16 == 0 ? 0.0 : 0.01 * wait(rng)));
    } else {
      const auto i = static_cast<std::uint32_t>(rng() % n);
      if (key[i] >= 0.0) {
        ref.erase({key[i], i});
        key[i] = -1.0;
        q.remove(i);
      }
    }
  }
}

TEST(CalendarQueue, TiesPopInIndexOrderAndNeverIsNotPopped) {
  CalendarQueue q(8);
  q.reset(0.0, 1.0);
  q.insert(5, 2.0);
  q.insert(3, 2.0);
  q.insert(7, CalendarQueue::never);
  q.insert(1, 1e9);  // far beyond the window: overflow
  EXPECT_EQ(q.top(), 3u);
  q.pop();
  EXPECT_EQ(q.top(), 5u);
  q.pop();
  EXPECT_EQ(q.top(), 1u);
  q.pop();
  EXPECT_EQ(q.top(), CalendarQueue::none);
  EXPECT_TRUE(q.contains(7));
}

}  // namespace
}  // namespace haff::md
