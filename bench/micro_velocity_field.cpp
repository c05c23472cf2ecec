// Cost of one sample of the velocity-field observables at the paper's size (N = 5x10^5,
// n = 0.02, 3D), on the engine's particle layout: the direct Fourier sums of structure_factor
// over the default shells, and split into the exact shells alone and the sparse ones alone; the
// currents of the three smallest shells that transverse_correlation evaluates at every lag; and
// the mesh pass of velocity_correlation at 32^3, 64^3 (default) and 128^3 points.
// docs/output.md compares these with the time of one collision per particle.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "md/common/view.hpp"
#include "md/edmd/particles.hpp"
#include "md/config/config.hpp"
#include "md/observers/structure_factor.hpp"
#include "md/observers/velocity_correlation.hpp"
#include "md/observers/wave_shells.hpp"

namespace {

using namespace haff::md;

struct Gas {
  std::vector<ParticleBlock<3>> blocks;
  Box<3> box;
  Counters counters{};
  explicit Gas(std::size_t N) : blocks(N) {
    box.edge.fill(std::cbrt(static_cast<double>(N) / 0.02));
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> where(0.0, box.edge[0]);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (std::size_t i = 0; i < N; ++i) {
      auto& b = blocks[i];
      b.hot.x = {where(gen), where(gen), where(gen)};
      b.hot.v = {normal(gen), normal(gen), normal(gen)};
      b.hot.t = 0.0;
      b.slot.id = static_cast<std::uint32_t>(i);
    }
  }
  [[nodiscard]] View<3> view() const {
    return View<3>(block_arrays<3>(blocks.data(), nullptr), blocks.size(), box, 1.0, 1.0, 0.0, counters);
  }
  [[nodiscard]] std::vector<double> edges() const { return {box.edge[0], box.edge[1], box.edge[2]}; }
};

const Gas& paper_gas() {
  static const Gas gas(500000);
  return gas;
}

// range(0): 0 default shells, 1 exact shells only, 2 the three smallest shells only.
void BM_StructureFactorSample(benchmark::State& state) {
  const Gas& gas = paper_gas();
  config::StructureConfig c;
  if (state.range(0) == 1) c.sparse_shells = 0;
  if (state.range(0) == 2) {
    c.sparse_shells = 0;
    c.exact_k = std::sqrt(3.0);
  }
  const WaveShells w = make_wave_shells(gas.edges(), 1.0, c);
  std::vector<double> out(w.shells() * structure_values);
  for (auto _ : state) {
    structure_factors(gas.view(), w, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vectors"] = static_cast<double>(w.vectors());
  state.counters["shells"] = static_cast<double>(w.shells());
}
BENCHMARK(BM_StructureFactorSample)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_VelocityCorrelationSample(benchmark::State& state) {
  const Gas& gas = paper_gas();
  // One sample point per iteration (3 of them).
  VelocityCorrelationRecorder<3> rec(Clock::tau, {0.0, 1.0, 2.0}, gas.edges(),
                                     static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) rec.sample(gas.view(), Clock::tau);
}
BENCHMARK(BM_VelocityCorrelationSample)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
