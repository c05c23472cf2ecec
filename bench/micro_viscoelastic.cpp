// Cost of the viscoelastic rule against constant restitution: the restitution call alone on
// random impact speeds, and whole engine runs (3D free cooling, N = 10^4, n = 0.02) per
// collision. Compare the two in one session with alternating repetitions, e.g.
//   haff-bench --benchmark_filter=Restitution --benchmark_repetitions=5
//              --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"

namespace {

std::vector<double> impact_speeds() {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.4);  // the normal relative velocity at T = 1
  std::vector<double> v(4096);
  for (double& x : v) x = -std::abs(g(rng));
  return v;
}

template <class Rule>
void restitution_calls(benchmark::State& state, Rule rule) {
  rule.resize(2);
  const auto v = impact_speeds();
  for (auto _ : state) {
    double acc = 0.0;
    for (double vn : v) acc += rule.restitution(0, 1, 1.0, vn);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(v.size()));
}
void BM_RestitutionCallConstant(benchmark::State& state) {
  restitution_calls(state, haff::md::ConstantRestitution(0.9));
}
void BM_RestitutionCallViscoelastic(benchmark::State& state) {
  restitution_calls(state, haff::md::ViscoelasticRestitution(0.08));
}
BENCHMARK(BM_RestitutionCallConstant);
BENCHMARK(BM_RestitutionCallViscoelastic);

// b = 0.08 gives r = 0.90 at the mean normal impact speed of T = 1, so both gases cool alike over
// the 2 x 10^5 collisions (20 per particle) of one iteration.
template <class Rule>
void engine_collisions(benchmark::State& state, Rule rule) {
  const auto init = haff::md::make_initial_state<3>(10000, 0.02, haff::md::Placement::random, 1.0, 4);
  constexpr std::uint64_t collisions = 200000;
  for (auto _ : state) {
    state.PauseTiming();
    haff::md::Engine<3, Rule> e(init, rule);
    state.ResumeTiming();
    e.run(haff::md::StopCondition::at_collisions(collisions));
    benchmark::DoNotOptimize(e.counters().collisions);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(collisions));
}
void BM_EngineRestitutionConstant(benchmark::State& state) {
  engine_collisions(state, haff::md::ConstantRestitution(0.9));
}
void BM_EngineRestitutionViscoelastic(benchmark::State& state) {
  engine_collisions(state, haff::md::ViscoelasticRestitution(0.08));
}
BENCHMARK(BM_EngineRestitutionConstant)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EngineRestitutionViscoelastic)->Unit(benchmark::kMillisecond);

}  // namespace
