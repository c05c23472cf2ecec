// `haff bench dt-study`: the convergence study of the white-noise thermostat's kick interval dt
// (paper/dt_study.md; driven by paper/scripts/dt_study.py). For each dt, an ensemble of R
// realisations runs through the ensemble driver of `haff run` (md/run/ensemble.hpp) with the
// standard observers: each starts from a Maxwellian at T0, equilibrates elastically, then cools
// under the thermostat to the steady state. Measured, in the collision clock:
//  - T(tau)/Ts during the transient (the temperature observable every tau = 1 below --transient),
//  - the steady T/Ts and a2 (temperature, velocity_moments), averaged per realisation over the
//    samples every tau = 1 in [--transient, --transient + --steady],
//  - the normalised velocity autocorrelation Cbar(lag) (velocity_autocorrelation_normalised from
//    waiting times every --lag-max in the steady window, on lags every --lag-step up to --lag-max),
//    averaged per realisation over its waiting times.
// Each realisation gives one number per quantity; the JSON line of a dt holds their mean over the
// realisations and its standard error (validation::mean_over_realisations).
#include "app/commands/bench_dt_study.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/study_pipeline.hpp"
#include "md/config/schema.hpp"
#include "md/thermostats/defaults.hpp"
#include "theory/closed_form/sonine.hpp"
#include "validation/estimators.hpp"
#include "validation/series.hpp"

namespace haff::app {

namespace {

struct StudyOptions {
  std::size_t N = 2000;
  double n = 0.02;
  double r = 0.8;
  double A = 0.001;
  double T0 = md::thermostat_defaults::T0;
  std::string fractions = "0.003,0.01,0.03,0.1,0.3,1";
  std::string noise = "uniform";
  int realisations = 8;
  double equilibrate = 20.0;
  double transient = 40.0;
  double steady = 200.0;
  double lag_max = 4.0;
  double lag_step = 0.2;
  std::uint64_t seed = 11;
  std::int64_t threads = 1;
};

// The sampling points of the study: every tau = 1 to the end; waiting times every lag_max from
// the start of the steady window, as long as their last lag lies inside it; lags every lag_step.
struct StudyGrids {
  std::vector<double> tau, waiting, lags;
};
StudyGrids study_grids(const StudyOptions& o) {
  StudyGrids g;
  const double end = o.transient + o.steady;
  for (double tau = 0.0; tau <= end; tau += 1.0) g.tau.push_back(tau);
  for (double w = o.transient; w + o.lag_max <= end; w += o.lag_max) g.waiting.push_back(w);
  const auto lags = static_cast<std::size_t>(std::llround(o.lag_max / o.lag_step));
  for (std::size_t k = 0; k <= lags; ++k) g.lags.push_back(o.lag_step * static_cast<double>(k));
  return g;
}

md::config::RunConfig study_run(const StudyOptions& o, double dt, const StudyGrids& g) {
  using md::config::format_real;
  const std::string toml = fmt::format(
      R"([system]
d = 3
N = {N}
n = {n}
seed = {seed}
[initial]
T0 = {T0}
velocity = "gaussian"
placement = "random"
[equilibration]
tau = {equilibrate}
[production]
r = {r}
tau_max = {end}
[thermostat]
kind = "white_noise"
A = {A}
dt = {dt}
noise = "{noise}"
[sampling]
observables = ["temperature", "velocity_moments"]
two_time = ["velocity_autocorrelation"]
tau_w = {waiting}
clock = "tau"
tau = {{ spacing = "list", values = {tau} }}
lag = {{ spacing = "list", values = {lags} }}
[ensemble]
realisations = {R}
)",
      fmt::arg("N", o.N), fmt::arg("n", format_real(o.n)), fmt::arg("seed", o.seed), fmt::arg("T0", format_real(o.T0)),
      fmt::arg("equilibrate", format_real(o.equilibrate)), fmt::arg("r", format_real(o.r)),
      fmt::arg("end", format_real(o.transient + o.steady)), fmt::arg("A", format_real(o.A)),
      fmt::arg("dt", format_real(dt)), fmt::arg("noise", o.noise), fmt::arg("waiting", toml_array(g.waiting)),
      fmt::arg("tau", toml_array(g.tau)), fmt::arg("lags", toml_array(g.lags)), fmt::arg("R", o.realisations));
  return study_config(toml, "haff bench dt-study");
}

// Mean and standard error over realisations of per-realisation values, as JSON numbers.
struct MeanSe {
  double mean, se;
};
MeanSe over_realisations(const std::vector<double>& per_realisation) {
  const auto e = validation::mean_over_realisations(per_realisation);
  return {e.value, e.stderr_};
}

nlohmann::json run_dt(const StudyOptions& o, double fraction) {
  namespace defaults = haff::md::thermostat_defaults;
  namespace series = validation::series;
  const double Ts = defaults::steady_temperature(3, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const double tmf = defaults::mean_free_time_at_steady_state(3, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const double dt = fraction * tmf;
  const StudyGrids g = study_grids(o);
  if (g.waiting.empty())
    throw std::invalid_argument(fmt::format("--steady ({}) must be at least --lag-max ({})", o.steady, o.lag_max));
  const auto results = run_study(study_run(o, dt, g), o.threads, "dt-study");

  const auto T = validation::one_time(results, series::temperature);
  const auto a2 = validation::one_time(results, series::velocity_moments, series::moment_a2);
  const auto acf = validation::two_time(results, series::vacf_normalised);
  const std::size_t R = T.count();
  // Per realisation: the steady averages, the transient curve and Cbar averaged over waiting times.
  std::vector<double> steady_T(R), steady_a2(R);
  std::vector<std::vector<double>> transient(T.grid.size()), cbar(acf.lag.size());
  for (std::size_t r = 0; r < R; ++r) {
    double sT = 0.0, sa = 0.0;
    std::size_t samples = 0;
    for (std::size_t p = 0; p < T.grid.size(); ++p) {
      if (T.grid[p] < o.transient) {
        transient[p].push_back(T.value[r][p] / Ts);
        continue;
      }
      sT += T.value[r][p] / Ts;
      sa += a2.value[r][p];
      ++samples;
    }
    steady_T[r] = sT / static_cast<double>(samples);
    steady_a2[r] = sa / static_cast<double>(samples);
    for (std::size_t l = 0; l < acf.lag.size(); ++l) {
      double s = 0.0;
      for (std::size_t w = 0; w < acf.waiting.size(); ++w) s += acf.value[r][w][l];
      cbar[l].push_back(s / static_cast<double>(acf.waiting.size()));
    }
  }
  auto column = [](const std::vector<std::vector<double>>& points) {
    nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array();
    for (const auto& p : points) {
      if (p.empty()) continue;  // a steady-window point
      const MeanSe m = over_realisations(p);
      mean.push_back(m.mean);
      se.push_back(m.se);
    }
    return std::make_pair(mean, se);
  };
  const MeanSe mT = over_realisations(steady_T), ma = over_realisations(steady_a2);
  const auto [tr_mean, tr_se] = column(transient);
  const auto [c_mean, c_se] = column(cbar);
  return {{"dt_over_mean_free_time", fraction},
          {"dt", dt},
          {"mean_free_time_at_Ts", tmf},
          {"Ts_closed_form", Ts},
          {"a2_van_noije_ernst", theory::closed_form::a2_linear(3, o.r, true)},
          {"N", o.N},
          {"n", o.n},
          {"r", o.r},
          {"A", o.A},
          {"T0", o.T0},
          {"noise", o.noise},
          {"realisations", o.realisations},
          {"T_over_Ts", mT.mean},
          {"T_over_Ts_se", mT.se},
          {"a2", ma.mean},
          {"a2_se", ma.se},
          {"transient_T_over_Ts", tr_mean},
          {"transient_T_over_Ts_se", tr_se},
          {"lag_tau", acf.lag},
          {"autocorrelation", c_mean},
          {"autocorrelation_se", c_se}};
}

}  // namespace

void register_bench_dt_study(CLI::App& bench) {
  auto o = std::make_shared<StudyOptions>();
  auto* cmd = bench.add_subcommand("dt-study", "Kick-interval convergence study of the white-noise thermostat");
  cmd->add_option("--N", o->N, "Number of particles");
  cmd->add_option("--n", o->n, "Number density");
  cmd->add_option("--r", o->r, "Restitution coefficient");
  cmd->add_option("--A", o->A, "Noise strength");
  cmd->add_option("--T0", o->T0, "Initial temperature");
  cmd->add_option("--fractions", o->fractions, "Comma-separated dt / mean free time at Ts");
  cmd->add_option("--noise", o->noise, "uniform or gaussian")->check(CLI::IsMember({"uniform", "gaussian"}));
  cmd->add_option("--realisations", o->realisations, "Realisations per dt");
  cmd->add_option("--equilibrate", o->equilibrate, "Elastic collisions per particle first");
  cmd->add_option("--transient", o->transient, "Collisions per particle before the steady window");
  cmd->add_option("--steady", o->steady, "Collisions per particle in the steady window");
  cmd->add_option("--lag-max", o->lag_max, "Largest autocorrelation lag (collisions per particle)");
  cmd->add_option("--lag-step", o->lag_step, "Autocorrelation lag step");
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->add_option("--threads", o->threads, "Threads of each ensemble (0: one per hardware thread)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o] {
    std::stringstream ss(o->fractions);
    std::string item;
    while (std::getline(ss, item, ',')) std::cout << run_dt(*o, std::stod(item)).dump() << std::endl;
  });
}

}  // namespace haff::app
