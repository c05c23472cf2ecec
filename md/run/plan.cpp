#include "md/run/plan.hpp"

#include <algorithm>
#include <cmath>

namespace haff::md::run {

std::int64_t collisions_at_tau(double tau, std::int64_t N) {
  if (!(tau > 0.0)) return 0;
  return static_cast<std::int64_t>(std::ceil(tau * static_cast<double>(N) / 2.0));
}

RecorderOptions recorder_options(const config::RunConfig& c) {
  const auto& h = c.sampling.histogram;
  RecorderOptions o;
  o.histogram.bins = static_cast<std::size_t>(h.bins);
  o.histogram.range = h.range;
  o.histogram.scaled = h.scaled;
  o.histogram.components = std::find(h.kinds.begin(), h.kinds.end(), "component") != h.kinds.end();
  o.histogram.speeds = std::find(h.kinds.begin(), h.kinds.end(), "speed") != h.kinds.end();
  if (c.system.N > 0 && (c.system.n || c.system.box)) o.box_edges = c.system.box_edges();
  o.sigma = c.system.sigma;
  if (c.system.boundary == config::Boundary::lees_edwards && c.system.shear_rate) o.shear_rate = *c.system.shear_rate;
  o.structure = c.sampling.structure;
  if (c.system.species_name) o.species = *c.system.species_name;
  return o;
}

namespace {

std::vector<std::pair<std::string, std::string>> attributes_of(const SeriesSpec& s) {
  std::vector<std::pair<std::string, std::string>> a{{"description", s.description}, {"units", s.units}};
  if (!s.components.empty()) a.emplace_back("components", s.components);
  // In the order HDF5 lists attributes (by name), so that a file read back compares equal.
  std::sort(a.begin(), a.end());
  return a;
}

void add_one_time(RunPlan& plan, const ObservableEntry& entry, config::Clock clock, const std::vector<double>& grid,
                  const std::string& prefix) {
  if (grid.empty()) return;
  RecorderPlan r;
  r.entry = &entry;
  r.setup.options = recorder_options(plan.config);
  r.setup.clock = clock;
  r.setup.points = grid;
  r.first = plan.layout.observables.size();
  for (const auto& spec : entry.series(r.setup.options)) {
    io::OneTimeSeries s;
    s.name = prefix + spec.name;
    s.clock = clock;
    s.grid = grid;
    if (clock == config::Clock::tau)
      for (double tau : grid) s.step.push_back(collisions_at_tau(tau, plan.config.system.N));
    s.value_shape = spec.value_shape;
    s.constants = spec.constants;
    s.attributes = attributes_of(spec);
    s.make_tables();
    plan.layout.observables.push_back(std::move(s));
    ++r.count;
  }
  plan.recorders.push_back(std::move(r));
}

}  // namespace

RunPlan make_plan(const config::RunConfig& config) {
  RunPlan plan;
  plan.config = config;
  const auto& s = config.sampling;
  const auto tau_grid = s.tau.expand();
  const auto t_grid = s.t.expand();
  // The velocity-field observables may sample on a grid of their own (sampling.structure.tau).
  const auto grid_of = [&](const std::string& name) -> const std::vector<double>& {
    const bool field = name == "structure_factor" || name == "velocity_correlation";
    return field && !s.structure.tau.empty() ? s.structure.tau : tau_grid;
  };
  for (const auto& name : s.observables)
    add_one_time(plan, find_observable(name), config::Clock::tau, grid_of(name), "");
  for (const auto& name : s.observables)
    add_one_time(plan, find_observable(name), config::Clock::time, t_grid, "t_grid/");
  if (!s.histogram.tau.empty())
    add_one_time(plan, find_observable("velocity_histogram"), config::Clock::tau, s.histogram.tau, "");
  const auto lags = s.lag.expand();
  if (!s.tau_w.empty() && !lags.empty())
    for (const auto& name : s.two_time) {
      const ObservableEntry& entry = find_observable(name);
      RecorderPlan r;
      r.entry = &entry;
      r.setup.options = recorder_options(config);
      r.setup.clock = s.clock;
      r.setup.waiting = s.tau_w;
      r.setup.lags = lags;
      r.dynamics = true;
      r.first = plan.layout.dynamics.size();
      for (const auto& spec : entry.series(r.setup.options)) {
        io::TwoTimeSeries t;
        t.name = spec.name;
        t.clock = s.clock;
        t.waiting = s.tau_w;
        t.lag = lags;
        t.value_shape = spec.value_shape;
        t.attributes = attributes_of(spec);
        t.make_tables();
        plan.layout.dynamics.push_back(std::move(t));
        ++r.count;
      }
      plan.recorders.push_back(std::move(r));
    }
  plan.snapshots = config.output.snapshots;
  return plan;
}

}  // namespace haff::md::run
