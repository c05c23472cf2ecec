// Pair prediction: the contact-time kernel on random approaching and receding pairs in cache,
// and the thermostat's noise draw (one Philox4x32-10 block per particle kick).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "md/edmd/predict.hpp"
#include "md/thermostats/noise.hpp"

namespace {

void BM_ContactTime(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), vel(-1.0, 1.0);
  std::vector<haff::md::Vec<3>> r(4096), v(4096);
  for (std::size_t k = 0; k < r.size(); ++k) {
    r[k] = {pos(rng), pos(rng), pos(rng)};
    v[k] = {vel(rng), vel(rng), vel(rng)};
  }
  for (auto _ : state) {
    double acc = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double t = haff::md::contact_time<3>(r[k], v[k], 1.0);
      acc += t < haff::md::never ? t : 0.0;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(r.size()));
}
BENCHMARK(BM_ContactTime);

void BM_WhiteNoiseIncrement(benchmark::State& state) {
  const auto dist = state.range(0) == 0 ? haff::md::NoiseDistribution::uniform : haff::md::NoiseDistribution::gaussian;
  std::uint32_t particle = 0;
  for (auto _ : state) {
    const auto xi =
        haff::md::white_noise_increment<3>(dist, 7, 0, haff::md::StreamPurpose::thermostat_kick, particle++, 3);
    benchmark::DoNotOptimize(xi);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WhiteNoiseIncrement)->Arg(0)->Arg(1);

}  // namespace
