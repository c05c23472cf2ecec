// Event calendar: the "hold" model of queue benchmarks (pop the earliest entry, reinsert it a
// random exponential time later) with one entry per particle, as in the engine. The bucketed
// calendar (md/edmd/calendar.hpp) against a binary heap with lazy deletion (std::priority_queue),
// the usual alternative.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <queue>
#include <random>
#include <utility>
#include <vector>

#include "md/edmd/calendar.hpp"

namespace {

void BM_CalendarHold(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  haff::md::CalendarQueue q(n);
  std::mt19937_64 rng(1);
  std::exponential_distribution<double> wait(1.0);
  q.reset(0.0, 2.0 / n);
  for (std::uint32_t i = 0; i < n; ++i) q.insert(i, wait(rng));
  for (auto _ : state) {
    const std::uint32_t i = q.top();
    const double t = q.key(i);
    q.pop();
    q.insert(i, t + wait(rng));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CalendarHold)->Arg(10000)->Arg(100000)->Arg(1000000);

// Binary heap of (time, particle) with a version per particle: updates push a new entry and the
// stale one is skipped when it surfaces.
void BM_BinaryHeapHold(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
  std::mt19937_64 rng(1);
  std::exponential_distribution<double> wait(1.0);
  for (std::uint32_t i = 0; i < n; ++i) q.push({wait(rng), i});
  for (auto _ : state) {
    const Entry e = q.top();
    q.pop();
    q.push({e.first + wait(rng), e.second});
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BinaryHeapHold)->Arg(10000)->Arg(100000)->Arg(1000000);

}  // namespace
