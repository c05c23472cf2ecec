#include "md/config/work_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "md/config/schema.hpp"
#include "md/edmd/cells.hpp"
#include "md/thermostats/defaults.hpp"
#include "theory/closed_form/collisions.hpp"

namespace haff::md::config {

namespace {

// Cell walls crossed per unit length of a free flight, per unit cell edge: d <|v_x|>/<|v|>.
double crossings_per_length(int d) {
  return d == 3 ? 1.5 : 4.0 / std::numbers::pi;
}

double cell_edge(int d, double n, double sigma) {
  return d == 3 ? default_cell_edge<3>(n, sigma) : default_cell_edge<2>(n, sigma);
}

// 0 * inf is no work, not NaN.
double times(double a, double b) {
  return a == 0.0 || b == 0.0 ? 0.0 : a * b;
}

}  // namespace

WorkEstimate estimate_work(const RunConfig& c) {
  WorkEstimate e;
  const auto& s = c.system;
  const int d = static_cast<int>(s.d);
  const double N = static_cast<double>(s.N), R = static_cast<double>(c.ensemble.realisations);
  const double n = s.number_density();
  const double omega1 = theory::closed_form::collision_frequency_at_unit_temperature(d, n, s.sigma, s.mass);
  const bool heated = c.thermostat.kind != ThermostatKind::named("none");
  double T = c.initial.T0;
  if (heated && c.production.r > 0.0 && c.production.r < 1.0)
    T = std::max(T, thermostat_defaults::steady_temperature(d, n, s.sigma, s.mass, c.production.r, c.thermostat.A,
                                                            static_cast<std::size_t>(s.N)));
  const double frequency = omega1 * std::sqrt(T);  // collisions per particle per unit time, at most

  // Production tau (an upper bound when only t_max ends it) and time (a lower bound).
  double tau = std::numeric_limits<double>::infinity();
  if (c.production.tau_max) tau = *c.production.tau_max;
  if (c.production.collisions_max) tau = std::min(tau, 2.0 * static_cast<double>(*c.production.collisions_max) / N);
  if (c.production.t_max) tau = std::min(tau, times(*c.production.t_max, frequency));
  double time = c.production.t_max ? *c.production.t_max : std::numeric_limits<double>::infinity();
  if (c.production.tau_max || c.production.collisions_max) time = std::min(time, tau / frequency);
  if (!std::isfinite(tau)) tau = 0.0;  // no end given: refused by the check itself
  if (!std::isfinite(time)) time = 0.0;

  const std::string per_run = fmt::format("system.N = {}, ensemble.realisations = {}", s.N, c.ensemble.realisations);
  auto add = [&](std::string what, std::string why, double events) {
    e.parts.push_back({std::move(what), std::move(why), events});
  };
  const double tau_all = c.equilibration.tau + tau;
  add("collisions",
      fmt::format("equilibration.tau = {}, production end tau = {:.3g}, {}", format_real(c.equilibration.tau), tau,
                  per_run),
      R * times(N / 2.0, tau_all));
  if (s.solver == Solver::edmd) {
    const double path = theory::closed_form::mean_free_path(d, n, s.sigma);
    const double edge = cell_edge(d, n, s.sigma);
    add("cell crossings between collisions",
        fmt::format("system.sigma = {} and a number density of {:.4g} give a mean free path of {:.3g} diameters, "
                    "flown across cells of edge {:.3g}",
                    format_real(s.sigma), n, path / s.sigma, edge),
        R * times(N * tau_all, times(path, crossings_per_length(d) / edge)));
  }
  if (heated && c.thermostat.dt && *c.thermostat.dt > 0.0)
    add("thermostat kicks",
        fmt::format("thermostat.dt = {} over a production time of at least {:.3g}, N velocities each",
                    format_real(*c.thermostat.dt), time),
        R * times(N, time / *c.thermostat.dt));

  std::sort(e.parts.begin(), e.parts.end(), [](const auto& a, const auto& b) { return a.events > b.events; });
  for (const auto& p : e.parts) e.events += std::isnan(p.events) ? std::numeric_limits<double>::infinity() : p.events;
  return e;
}

namespace {

std::string parts_text(const WorkEstimate& e) {
  std::string out;
  for (const auto& p : e.parts) {
    if (!(p.events >= 0.05 * e.events) && !out.empty()) continue;
    out += fmt::format("{}{} {:.2g} ({})", out.empty() ? "" : "; ", p.what, p.events, p.why);
  }
  return out;
}

}  // namespace

std::string unfinishable_run_error(const RunConfig& config) {
  const auto e = estimate_work(config);
  if (!(e.events > unfinishable_events)) return {};
  return fmt::format(
      "the run would take about {:.2g} events for its ensemble.realisations = {} realisations of system.N = {} "
      "particles, more than can ever finish ({:.0e} events take 30 years at 10^9 per second). Most of it: {}",
      e.events, config.ensemble.realisations, config.system.N, unfinishable_events, parts_text(e));
}

std::string long_run_warning(const RunConfig& config) {
  const auto e = estimate_work(config);
  if (!(e.events > long_run_events) || e.events > unfinishable_events) return {};
  return fmt::format(
      "the run will take about {:.2g} events for its ensemble.realisations = {} realisations of system.N = {} "
      "particles (the paper-scale ensemble of paper/README.md is about 2 10^11; at 5 10^6 events per second, the "
      "rate of docs/engine.md, this is {:.0f} days on one core). Most of it: {}",
      e.events, config.ensemble.realisations, config.system.N, e.events / 5e6 / 86400.0, parts_text(e));
}

}  // namespace haff::md::config
