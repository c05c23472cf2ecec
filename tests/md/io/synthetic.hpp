#pragma once
// Synthetic ensemble results shaped exactly as a configuration asks, for testing the writer, the
// reader and merging without the engine. Every realisation's values come from its own stream keyed
// on (seed, realisation), so any subset of realisations reproduces the same records.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/results.hpp"

namespace haff::md::io::test {

inline std::mt19937_64 stream(const config::RunConfig& c, std::int64_t realisation, std::uint64_t salt) {
  std::seed_seq seq{static_cast<std::uint64_t>(c.system.seed), static_cast<std::uint64_t>(realisation), salt};
  return std::mt19937_64(seq);
}

// One realisation's records for every series of `results`, as an engine's observers would make
// them: a Haff-like decay T = 1/(1 + tau/10)^2 with noise; the last sample is missing (NaN) in odd
// realisations, as if they had stopped early.
inline void add_realisation(const config::RunConfig& c, EnsembleResults& results, std::int64_t r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t salt = 1;
  for (auto& s : results.observables) {
    auto gen = stream(c, r, salt++);
    std::normal_distribution<double> noise(0.0, 0.01);
    const std::size_t n = s.grid.size();
    const std::size_t per = s.values.record_size() / std::max<std::size_t>(1, n);
    std::vector<double> values(s.values.record_size()), other(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double tau = s.clock == config::Clock::tau ? s.grid[i] : 0.3 * s.grid[i];
      for (std::size_t k = 0; k < per; ++k)
        values[i * per + k] = (1.0 + static_cast<double>(k)) / std::pow(1.0 + tau / 10.0, 2) * (1.0 + noise(gen));
      other[i] = s.clock == config::Clock::tau ? s.grid[i] / 0.3 * (1.0 + noise(gen)) : tau * (1.0 + noise(gen));
    }
    if (r % 2 == 1 && n > 1) {
      for (std::size_t k = 0; k < per; ++k) values[(n - 1) * per + k] = nan;
      other[n - 1] = nan;
    }
    s.values.insert(r, std::move(values));
    s.other_clock.insert(r, std::move(other));
  }
  for (auto& s : results.dynamics) {
    auto gen = stream(c, r, salt++);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::vector<double> values(s.values.record_size());
    for (std::size_t w = 0; w < s.waiting.size(); ++w)
      for (std::size_t l = 0; l < s.lag.size(); ++l) {
        const bool beyond = c.production.tau_max && s.waiting[w] + s.lag[l] > *c.production.tau_max;
        values[w * s.lag.size() + l] = beyond ? nan : std::exp(-0.3 * s.lag[l]) * (1.0 + noise(gen));
      }
    s.values.insert(r, std::move(values));
  }
}

// The series a configuration asks for (tau grid, t grid, histograms, two-time functions), filled
// for realisations [first, first + count).
inline EnsembleResults make_results(const config::RunConfig& c, std::int64_t first, std::int64_t count) {
  EnsembleResults results;
  const double half_N = 0.5 * static_cast<double>(c.system.N);
  auto one_time = [&](const std::string& name, config::Clock clock, std::vector<double> grid,
                      std::vector<std::size_t> shape) {
    OneTimeSeries s;
    s.name = name;
    s.clock = clock;
    s.grid = std::move(grid);
    if (clock == config::Clock::tau)
      for (double tau : s.grid) s.step.push_back(std::llround(tau * half_N));
    s.value_shape = std::move(shape);
    s.make_tables();
    return s;
  };
  auto shape_of = [](const std::string& name) {
    return name == "velocity_moments" ? std::vector<std::size_t>{3} : std::vector<std::size_t>{};
  };
  for (const auto& name : c.sampling.observables) {
    results.observables.push_back(one_time(name, config::Clock::tau, c.sampling.tau.expand(), shape_of(name)));
    auto& s = results.observables.back();
    s.attributes.emplace_back("description", "synthetic " + name);
  }
  if (const auto t = c.sampling.t.expand(); !t.empty())
    for (const auto& name : c.sampling.observables)
      results.observables.push_back(one_time("t_grid/" + name, config::Clock::time, t, shape_of(name)));
  const auto& h = c.sampling.histogram;
  if (!h.tau.empty())
    for (const auto& kind : h.kinds) {
      auto s = one_time("velocity_histogram/" + kind, config::Clock::tau, h.tau, {static_cast<std::size_t>(h.bins)});
      std::vector<double> edges(static_cast<std::size_t>(h.bins) + 1);
      const double lo = kind == "speed" ? 0.0 : -h.range;
      for (std::size_t i = 0; i < edges.size(); ++i)
        edges[i] = lo + (h.range - lo) * static_cast<double>(i) / static_cast<double>(h.bins);
      s.constants.emplace_back("bin_edges", edges);
      results.observables.push_back(std::move(s));
    }
  if (!c.sampling.tau_w.empty())
    for (const auto& name : c.sampling.two_time) {
      TwoTimeSeries s;
      s.name = name;
      s.clock = c.sampling.clock;
      s.waiting = c.sampling.tau_w;
      s.lag = c.sampling.lag.expand();
      s.make_tables();
      results.dynamics.push_back(std::move(s));
    }
  for (std::int64_t r = first; r < first + count; ++r) add_realisation(c, results, r);
  return results;
}

// Positions and velocities of a snapshot: N x d values each.
inline std::vector<double> snapshot_values(const config::RunConfig& c, std::uint64_t salt) {
  auto gen = stream(c, c.ensemble.first, 1000 + salt);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(static_cast<std::size_t>(c.system.N * c.system.d));
  for (auto& x : v) x = u(gen);
  return v;
}

}  // namespace haff::md::io::test
