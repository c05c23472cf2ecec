#pragma once
// What a run measures, decided once from its configuration: which recorders to create (through
// the registry of observables) with their sample points, and the layout of the results, i.e. the
// empty ensemble tables every realisation's records go into. Realisations, checkpoints, the
// ensemble reduction and the output file all follow this one plan.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/results.hpp"
#include "md/observers/registry.hpp"

namespace haff::md::run {

struct RecorderPlan {
  const ObservableEntry* entry = nullptr;
  RecorderSetup setup;    // options, clock and sample points, from the configuration
  bool dynamics = false;  // its series go to layout.dynamics (else layout.observables)
  std::size_t first = 0;  // index of its first series there
  std::size_t count = 0;  // number of series
};

struct RunPlan {
  config::RunConfig config;
  std::vector<RecorderPlan> recorders;
  io::EnsembleResults layout;     // empty tables, series in recorder order
  std::vector<double> snapshots;  // production tau of particle snapshots (first realisation only)
};

// One-time series on the tau grid (named as the observable), then the same on the t grid
// ("t_grid/<name>"), then the histograms ("velocity_histogram/<kind>"); two-time series in
// sampling.two_time order. A two-time function with an empty lag grid measures nothing and is
// left out.
RunPlan make_plan(const config::RunConfig& config);

// What the recorders take from the configuration (sampling.histogram).
RecorderOptions recorder_options(const config::RunConfig& config);

// The collision count at which the engine samples tau (the smallest C with 2 C / N >= tau; the
// same expression as Engine's, see md/common/observer.hpp).
std::int64_t collisions_at_tau(double tau, std::int64_t N);

}  // namespace haff::md::run
