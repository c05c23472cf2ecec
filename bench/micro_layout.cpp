// Why the engine packs each particle's position, velocity and local time into one 64-byte record:
// a neighbour scan gathers particles scattered in memory. The same pair check over random
// particles with structure-of-arrays storage (7 arrays: one cache line per coordinate) and with
// packed records (one cache line per particle).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "md/edmd/particles.hpp"
#include "md/edmd/predict.hpp"

namespace {

std::vector<std::uint32_t> random_indices(std::size_t n, std::size_t count) {
  std::mt19937_64 rng(5);
  std::vector<std::uint32_t> idx(count);
  for (auto& i : idx) i = static_cast<std::uint32_t>(rng() % n);
  return idx;
}

void BM_GatherPairCheckSoA(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n), t(n);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = u(rng), y[i] = u(rng), z[i] = u(rng), vx[i] = u(rng) - 50, vy[i] = u(rng) - 50, vz[i] = u(rng) - 50;
    t[i] = 0.0;
  }
  const auto idx = random_indices(n, 1 << 16);
  for (auto _ : state) {
    double acc = 0.0;
    for (const std::uint32_t j : idx) {
      const double dt = 1.0 - t[j];
      const haff::md::Vec<3> r{x[j] + vx[j] * dt - 50, y[j] + vy[j] * dt - 50, z[j] + vz[j] * dt - 50};
      const haff::md::Vec<3> v{vx[j], vy[j], vz[j]};
      const double c = haff::md::contact_time<3>(r, v, 1.0);
      acc += c < haff::md::never ? c : 0.0;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(idx.size()));
}
BENCHMARK(BM_GatherPairCheckSoA)->Arg(100000)->Arg(1000000);

void BM_GatherPairCheckPacked(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<haff::md::Particle<3>> p(n);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (auto& q : p) {
    q.x = {u(rng), u(rng), u(rng)};
    q.v = {u(rng) - 50, u(rng) - 50, u(rng) - 50};
  }
  const auto idx = random_indices(n, 1 << 16);
  for (auto _ : state) {
    double acc = 0.0;
    for (const std::uint32_t j : idx) {
      const auto& q = p[j];
      const double dt = 1.0 - q.t;
      const haff::md::Vec<3> r{q.x[0] + q.v[0] * dt - 50, q.x[1] + q.v[1] * dt - 50, q.x[2] + q.v[2] * dt - 50};
      const double c = haff::md::contact_time<3>(r, q.v, 1.0);
      acc += c < haff::md::never ? c : 0.0;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(idx.size()));
}
BENCHMARK(BM_GatherPairCheckPacked)->Arg(100000)->Arg(1000000);

}  // namespace
