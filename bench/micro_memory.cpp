// The machine's memory floor under the engine's access pattern: random 64-byte lines in a working
// set of a given size (the engine's particle blocks are 128 bytes each, 13 MB at N = 10^5 and
// 64 MB at 5x10^5, in 2 MiB huge-page-advised memory like md/common/huge_buffer.hpp).
//
// - BM_DependentLoad: each load's address comes from the previous load (a random cyclic
//   permutation): the full latency of one miss, the cost of a chain such as a calendar bucket or a
//   cell list followed link by link.
// - BM_IndependentLoads: the same lines at addresses known in advance (a precomputed random
//   sequence), so the core keeps many misses in flight: the best cost per line any algorithm that
//   touches random lines can reach. docs/engine.md, "Performance", divides the lines an event-driven
//   collision must touch by this figure to bound the collision rate from above.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "md/common/huge_buffer.hpp"

namespace {

struct alignas(64) Line {
  std::uint64_t next;
  std::uint64_t pad[7];
};
static_assert(sizeof(Line) == 64);

std::size_t lines_of(const benchmark::State& state) {
  return static_cast<std::size_t>(state.range(0)) * (std::size_t{1} << 20) / sizeof(Line);
}

// A single random cycle through all lines (Sattolo's algorithm), so a chase visits every line.
haff::md::HugeBuffer<Line> random_cycle(std::size_t n) {
  std::vector<std::uint64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(11);
  for (std::size_t i = n - 1; i > 0; --i) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(rng);
    std::swap(order[i], order[j]);
  }
  auto lines = haff::md::allocate_huge<Line>(n);
  for (std::size_t i = 0; i < n; ++i) lines.get()[order[i]] = Line{order[(i + 1) % n], {}};
  return lines;
}

void BM_DependentLoad(benchmark::State& state) {
  const std::size_t n = lines_of(state);
  const auto lines = random_cycle(n);
  constexpr long steps = 1 << 20;
  std::uint64_t p = 0;
  for (auto _ : state) {
    for (long s = 0; s < steps; ++s) p = lines.get()[p].next;
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations() * steps);
  state.counters["ns_per_load"] = benchmark::Counter(static_cast<double>(state.iterations() * steps),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DependentLoad)->ArgName("MiB")->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

void BM_IndependentLoads(benchmark::State& state) {
  const std::size_t n = lines_of(state);
  const auto lines = random_cycle(n);
  std::vector<std::uint32_t> idx(std::size_t{1} << 20);
  std::mt19937_64 rng(12);
  for (auto& i : idx) i = static_cast<std::uint32_t>(rng() % n);
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (const std::uint32_t i : idx) sum += lines.get()[i].next;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(idx.size()));
  state.counters["ns_per_load"] = benchmark::Counter(static_cast<double>(state.iterations() * idx.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_IndependentLoads)->ArgName("MiB")->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

}  // namespace
