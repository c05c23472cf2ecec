// `haff bench dsmc-study`: the long DSMC runs behind the tables of docs/dsmc.md, one JSON object
// per run (scripts/dsmc_study.sh runs the set, scripts/dsmc_study_table.py makes the tables):
//   haff bench dsmc-study hcs  --d 3 --r 0.8 [--N 100000 --tau 2000 --seed 1]
//       the homogeneous cooling state: a2, a3, the cooling rate per collision
//   haff bench dsmc-study wn   --d 3 --r 0.8 [--kick global|poisson --noise uniform|gaussian --dt 0.01]
//       the white-noise steady state (kick interval dt in mean free times): Ts/Ts_theory, a2, a3
//   haff bench dsmc-study vacf --d 3 [--r 1]
//       the velocity autocorrelation from many waiting times: local decay rates, its integral
// Each is one realisation of a `haff run` configuration (system.solver = "dsmc") through the
// ensemble driver with the standard observers: temperature, sonine_coefficients (a2, a3) and the
// two-time velocity_autocorrelation. The gas relaxes at the production restitution (and, for
// wn, under the thermostat) for --tau-relax collisions per particle before the samples count:
// the configuration has no equilibration and its sampling grids start at --tau-relax. Means and
// errors are the validation harness's (validation/estimators.hpp, md/stats/blocking.hpp): blocking
// over the time series of the one realisation, and for the autocorrelation the mean over waiting
// times 12 collisions apart, which are the independent units there.
#include "app/commands/bench_dsmc_study.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/study_pipeline.hpp"
#include "md/config/schema.hpp"
#include "md/run/plan.hpp"
#include "md/stats/blocking.hpp"
#include "theory/collision_frequency.hpp"
#include "theory/second_sonine.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"
#include "theory/steady_state.hpp"
#include "theory/vacf.hpp"
#include "validation/estimators.hpp"
#include "validation/series.hpp"

namespace haff::app {

namespace {

namespace th = haff::theory;
using md::config::format_real;

struct DsmcStudyOptions {
  int d = 3;
  double r = 0.8;
  double n = 0.02;
  long long N = 100000;
  double tau = 2000.0;
  double tau_relax = 30.0;
  long long seed = 1;
  std::string kick = "global";
  std::string noise = "uniform";
  double dt = 0.01;  // mean free times
  int waits = 200;
};

// The series of a Sonine coefficient, as the sonine_coefficients observable writes it.
constexpr std::string_view sonine_coefficients = "sonine_coefficients";
constexpr std::size_t sonine_a2 = 0, sonine_a3 = 1;

// One DSMC realisation of `thermostat` (TOML of the [thermostat] table) and `sampling`.
md::io::EnsembleResults run_dsmc(const DsmcStudyOptions& o, double tau_max, const std::string& thermostat,
                                 const std::string& sampling, std::string_view study) {
  const std::string toml = fmt::format(
      R"([system]
d = {d}
N = {N}
n = {n}
seed = {seed}
solver = "dsmc"
[initial]
T0 = 1.0
velocity = "gaussian"
[equilibration]
tau = 0.0
[production]
r = {r}
tau_max = {tau_max}
[thermostat]
{thermostat}
[sampling]
{sampling}
[ensemble]
realisations = 1
)",
      fmt::arg("d", o.d), fmt::arg("N", o.N), fmt::arg("n", format_real(o.n)), fmt::arg("seed", o.seed),
      fmt::arg("r", format_real(o.r)), fmt::arg("tau_max", format_real(tau_max)), fmt::arg("thermostat", thermostat),
      fmt::arg("sampling", sampling));
  return run_study(study_config(toml, study), 1, "dsmc-study");
}

// A one-time sampling table: the observables every collision per particle from tau_relax to the end.
std::string every_collision(const DsmcStudyOptions& o) {
  std::vector<double> grid;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(o.tau); ++k)
    grid.push_back(o.tau_relax + static_cast<double>(k));
  return fmt::format(
      "observables = [\"temperature\", \"sonine_coefficients\"]\ntau_w = []\n"
      "tau = {{ spacing = \"list\", values = {} }}",
      toml_array(grid));
}

// The time average of one run's series with its blocking error: the analysis behind the
// harness's validation::blocking_mean, called directly for its plateau flag.
nlohmann::json blocked(const std::vector<double>& x) {
  const auto b = md::stats::blocking_analysis(x);
  return {{"mean", b.mean}, {"se", b.error()}, {"converged", b.converged}};
}

nlohmann::json hcs(const DsmcStudyOptions& o) {
  const auto results =
      run_dsmc(o, o.tau_relax + o.tau, "kind = \"none\"", every_collision(o), "haff bench dsmc-study hcs");
  const auto T = validation::one_time(results, validation::series::temperature);
  const auto a2 = validation::one_time(results, sonine_coefficients, sonine_a2);
  const auto a3 = validation::one_time(results, sonine_coefficients, sonine_a3);
  // -d ln T / d tau between neighbouring samples, over the exact tau = 2 C / N of each.
  std::vector<double> rate;
  for (std::size_t k = 1; k < T.grid.size(); ++k)
    rate.push_back(std::log(T.value[0][k - 1] / T.value[0][k]) * static_cast<double>(o.N) /
                   (2.0 * static_cast<double>(T.step[k] - T.step[k - 1])));
  const auto s2 = th::second_sonine(o.d, o.r, th::SonineState::homogeneous_cooling);
  return {{"state", "hcs"},
          {"d", o.d},
          {"r", o.r},
          {"N", o.N},
          {"tau", o.tau},
          {"seed", o.seed},
          {"a2", blocked(a2.value[0])},
          {"a3", blocked(a3.value[0])},
          {"cooling_rate_per_collision", blocked(rate)},
          {"a2_vne", th::a2_linear(o.d, o.r, th::SonineState::homogeneous_cooling)},
          {"a2_bp", th::a2_nonlinear(o.d, o.r, th::SonineState::homogeneous_cooling)},
          {"a2_second_sonine", s2.a2},
          {"a3_second_sonine", s2.a3}};
}

nlohmann::json wn(const DsmcStudyOptions& o) {
  const th::Gas gas{o.d, o.n, 1.0, 1.0};
  const double a2_vne = th::a2_linear(o.d, o.r, th::SonineState::white_noise);
  // A such that the first-Sonine Ts is 1.
  const double H =
      (1.0 - o.r * o.r) / o.d * (1.0 + 3.0 * a2_vne / 16.0) * th::collision_frequency_unit_temperature(gas);
  const double A = 12.0 * H / (1.0 - 1.0 / static_cast<double>(o.N));
  const th::SteadyState ss = th::steady_state(gas, o.r, th::WhiteNoiseHeating{A, 1.0 / 12.0, o.N});
  const std::string thermostat = fmt::format("kind = \"{}\"\nA = {}\ndt = {}\nnoise = \"{}\"",
                                             o.kick == "poisson" ? "white_noise_poisson" : "white_noise",
                                             format_real(A), format_real(o.dt * ss.mean_free_time), o.noise);
  const auto results = run_dsmc(o, o.tau_relax + o.tau, thermostat, every_collision(o), "haff bench dsmc-study wn");
  const auto T = validation::one_time(results, validation::series::temperature);
  std::vector<double> T_over_theory;
  for (double t : T.value[0]) T_over_theory.push_back(t / ss.Ts);
  const auto s2 = th::second_sonine(o.d, o.r, th::SonineState::white_noise);
  return {{"state", "white_noise"},
          {"kick", o.kick},
          {"noise", o.noise},
          {"dt_mean_free_times", o.dt},
          {"d", o.d},
          {"r", o.r},
          {"N", o.N},
          {"tau", o.tau},
          {"seed", o.seed},
          {"Ts_over_theory", blocked(T_over_theory)},
          {"a2", blocked(validation::one_time(results, sonine_coefficients, sonine_a2).value[0])},
          {"a3", blocked(validation::one_time(results, sonine_coefficients, sonine_a3).value[0])},
          {"a2_vne", a2_vne},
          {"a2_bp", th::a2_nonlinear(o.d, o.r, th::SonineState::white_noise)},
          {"a2_second_sonine", s2.a2},
          {"a3_second_sonine", s2.a3}};
}

// Velocity autocorrelation from `waits` waiting times 12 collisions apart (in a cooling gas the
// normalised C in the tau clock is stationary). Cbar(lag) is averaged over the waiting times;
// reported are -ln Cbar(lag)/lag, local rates between lags, and the integral of Cbar over the lags
// (trapezoidal, to lag 12 where Cbar < e^-7), i.e. 1/gamma_eff, against the first Sonine 1/gamma.
nlohmann::json vacf(const DsmcStudyOptions& o) {
  std::vector<double> waiting, lags;
  for (int w = 0; w < o.waits; ++w) waiting.push_back(o.tau_relax + 12.0 * w);
  for (int k = 1; k <= 120; ++k) lags.push_back(0.1 * k);
  const std::string sampling = fmt::format(
      "observables = []\ntau = {{ spacing = \"none\" }}\ntwo_time = [\"velocity_autocorrelation\"]\n"
      "clock = \"tau\"\ntau_w = {}\nlag = {{ spacing = \"list\", values = {} }}",
      toml_array(waiting), toml_array(lags));
  const auto results =
      run_dsmc(o, o.tau_relax + 12.0 * o.waits, "kind = \"none\"", sampling, "haff bench dsmc-study vacf");
  const auto C = validation::two_time(results, validation::series::vacf_normalised);
  const auto N = static_cast<std::int64_t>(o.N);
  // Per waiting time: Cbar at each lag and its integral over the exact lags 2 (C(w + lag) - C(w)) / N.
  std::vector<std::vector<double>> at_lag(lags.size());
  std::vector<double> integral;
  for (std::size_t w = 0; w < C.waiting.size(); ++w) {
    const double tw = C.waiting[w];
    double area = 0, prev_lag = 0, prev = 1;
    for (std::size_t k = 0; k < C.lag.size(); ++k) {
      const double c = C.value[0][w][k];
      const double lag =
          2.0 * static_cast<double>(md::run::collisions_at_tau(tw + C.lag[k], N) - md::run::collisions_at_tau(tw, N)) /
          static_cast<double>(N);
      at_lag[k].push_back(c);
      area += 0.5 * (c + prev) * (lag - prev_lag);
      prev = c;
      prev_lag = lag;
    }
    integral.push_back(area);
  }
  std::vector<validation::Estimate> Cbar;
  for (const auto& x : at_lag) Cbar.push_back(validation::mean_over_realisations(x));
  // -ln Cbar at lag index k, and its standard error by the delta method.
  auto minus_ln = [&](std::size_t k) { return -std::log(Cbar[k].value); };
  auto minus_ln_se = [&](std::size_t k) { return Cbar[k].stderr_ / Cbar[k].value; };
  nlohmann::json profile = nlohmann::json::array(), rates = nlohmann::json::array();
  for (std::size_t k : {0u, 4u, 9u, 19u, 29u, 49u, 79u})
    profile.push_back(
        {{"lag", lags[k]}, {"minus_ln_C_over_lag", minus_ln(k) / lags[k]}, {"se", minus_ln_se(k) / lags[k]}});
  const std::vector<std::pair<std::size_t, std::size_t>> spans{{0, 4}, {4, 9}, {9, 19}, {19, 29}, {29, 49}, {49, 79}};
  for (const auto& [a, b] : spans)
    rates.push_back(
        {{"lag_from", lags[a]}, {"lag_to", lags[b]}, {"rate", (minus_ln(b) - minus_ln(a)) / (lags[b] - lags[a])}});
  const double gamma_theory = th::vacf_decay_rate(th::VacfModel::hard_spheres, o.d, o.r,
                                                  th::a2_linear(o.d, o.r, th::SonineState::homogeneous_cooling));
  const auto area = validation::mean_over_realisations(integral);
  return {{"state", "vacf"},
          {"d", o.d},
          {"r", o.r},
          {"N", o.N},
          {"waits", o.waits},
          {"seed", o.seed},
          {"profile", profile},
          {"local_rates", rates},
          {"integral", {{"mean", area.value}, {"se", area.stderr_}}},
          {"gamma_theory_first_sonine", gamma_theory},
          {"one_over_gamma_theory", 1.0 / gamma_theory}};
}

}  // namespace

void register_bench_dsmc_study(CLI::App& bench) {
  auto* study = bench.add_subcommand("dsmc-study", "DSMC studies behind docs/dsmc.md (one JSON object per run)");
  study->require_subcommand(1);
  auto o = std::make_shared<DsmcStudyOptions>();
  auto common = [&](CLI::App* c) {
    c->add_option("--d", o->d, "Dimension, 2 or 3")->check(CLI::IsMember({2, 3}));
    c->add_option("--r", o->r, "Restitution coefficient")->check(CLI::Range(0.0, 1.0));
    c->add_option("--n", o->n, "Number density (sets the Enskog chi)");
    c->add_option("--N", o->N, "Number of simulated particles");
    c->add_option("--tau", o->tau, "Sampled collisions per particle (hcs, wn)");
    c->add_option("--tau-relax", o->tau_relax, "Collisions per particle before the samples count");
    c->add_option("--seed", o->seed, "Random seed");
  };
  auto* h = study->add_subcommand("hcs", "Homogeneous cooling state: a2, a3, cooling rate");
  common(h);
  h->callback([o] { std::cout << hcs(*o).dump() << std::endl; });
  auto* w = study->add_subcommand("wn", "White-noise steady state: Ts, a2, a3");
  common(w);
  w->add_option("--kick", o->kick, "global or poisson kicks")->check(CLI::IsMember({"global", "poisson"}));
  w->add_option("--noise", o->noise, "uniform or gaussian kicks")->check(CLI::IsMember({"uniform", "gaussian"}));
  w->add_option("--dt", o->dt, "Kick interval in mean free times");
  w->callback([o] { std::cout << wn(*o).dump() << std::endl; });
  auto* v = study->add_subcommand("vacf", "Velocity autocorrelation: local rates and integral");
  common(v);
  v->add_option("--waits", o->waits, "Waiting times, 12 collisions per particle apart");
  v->callback([o] { std::cout << vacf(*o).dump() << std::endl; });
}

}  // namespace haff::app
