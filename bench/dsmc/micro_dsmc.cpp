// Costs of the DSMC building blocks (md/dsmc/): the random stream, the impact laws and the
// collision loop per collision for both kernels at a size that outgrows the L2 cache. The
// end-to-end figure is `haff bench dsmc` (app/commands/bench_dsmc.cpp).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"

namespace {

using namespace haff::md;

void BM_DsmcRandomWords(benchmark::State& state) {
  dsmc::RandomStream rng(1, 0);
  std::uint32_t acc = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1024; ++k) acc ^= rng.next32();
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_DsmcRandomWords);

template <class K>
void BM_DsmcImpact(benchmark::State& state) {
  dsmc::RandomStream rng(1, 0);
  const Vec<3> g{0.3, -1.1, 0.4};
  const double g2 = norm2<3>(g);
  double acc = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1024; ++k) acc += K::sample(g, g2, rng).gn_abs2;
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_DsmcImpact<dsmc::HardSphereKernel<3>>);
BENCHMARK(BM_DsmcImpact<dsmc::MaxwellKernel<3>>);

// Elastic collisions from a Maxwellian (a cooling gas would freeze out over the many iterations
// Google Benchmark chooses), timed per collision; one iteration = N/2 collisions (tau += 1).
template <int D, class K>
void BM_DsmcCollisions(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  dsmc::Parameters p;
  p.restitution = 1.0;
  p.chi = 1.0267;
  p.maxwell_frequency = 0.15;
  dsmc::Simulation<D, K> sim(draw_velocities<D>(n, VelocityDistribution::gaussian, 1.0, 1.0, 1, 0), p);
  double tau = 0.0;
  for (auto _ : state) {
    tau += 1.0;
    sim.run(StopCondition::at_tau(tau));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(sim.counters().collisions));
  state.counters["acceptance"] =
      static_cast<double>(sim.counters().collisions) / static_cast<double>(sim.scheme_stats().candidates);
}
BENCHMARK(BM_DsmcCollisions<3, dsmc::HardSphereKernel<3>>)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DsmcCollisions<2, dsmc::HardSphereKernel<2>>)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DsmcCollisions<3, dsmc::MaxwellKernel<3>>)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
