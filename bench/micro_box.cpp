// Cost of folding coordinates back into the periodic box (done on every position update).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "md/common/box.hpp"

namespace {

void BM_BoxWrap(benchmark::State& state) {
  const haff::md::Box<3> box{{292.4, 292.4, 292.4}};
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 302.0);
  std::vector<double> xs(4096);
  for (auto& x : xs) x = u(rng);
  for (auto _ : state) {
    double acc = 0.0;
    for (double x : xs) acc += box.wrap(x, 0);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(xs.size()));
}
BENCHMARK(BM_BoxWrap);

}  // namespace
