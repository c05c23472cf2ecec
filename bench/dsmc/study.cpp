// haff-dsmc-study: the long DSMC runs behind the tables of docs/dsmc.md, one JSON object per run.
//   haff-dsmc-study hcs  --d 3 --r 0.8 [--N 100000 --tau 2000 --seed 1]
//       the homogeneous cooling state: a2, a3, the cooling rate per collision
//   haff-dsmc-study wn   --d 3 --r 0.8 [--kick global|poisson --noise uniform|gaussian --dt 0.01]
//       the white-noise steady state (kick interval dt in mean free times): Ts/Ts_theory, a2, a3
//   haff-dsmc-study vacf --d 3 [--r 1]
//       the velocity autocorrelation from many waiting times: local decay rates, its integral
// bench/dsmc/study_table.sh runs the set of docs/dsmc.md. Thermostats and the velocity
// autocorrelation are the engine's (md/thermostats/, md/observers/); a3 needs <c^6>, which only
// the study's SonineObserver measures.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "md/config/config.hpp"
#include "md/dsmc/simulation.hpp"
#include "md/init/velocities.hpp"
#include "md/observers/schedule.hpp"
#include "md/observers/velocity_autocorrelation.hpp"
#include "md/run/plan.hpp"
#include "md/stats/blocking.hpp"
#include "md/stats/running.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"
#include "theory/collision_frequency.hpp"
#include "theory/second_sonine.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"
#include "theory/steady_state.hpp"
#include "theory/vacf.hpp"

namespace {

using namespace haff::md;
namespace th = haff::theory;

struct Options {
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

// a2 and a3 from the moments of the centre-of-mass-frame velocities: with c^2 = v^2/(2T),
// <c^4>/<c^4>_M = 1 + a2 and <c^6>/<c^6>_M = 1 + 3 a2 - a3 for the Sonine expansion.
template <int D>
class SonineObserver final : public Observer<D> {
 public:
  explicit SonineObserver(SampleSchedule s) : schedule_(std::move(s)) {}
  [[nodiscard]] double next_tau() const override { return schedule_.next_on(Clock::tau); }
  void sample(const View<D>& view, Clock) override {
    const std::size_t n = view.size();
    Vec<D> mean{};
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < D; ++k) mean[k] += view.velocity(i)[k] / static_cast<double>(n);
    double m2 = 0, m4 = 0, m6 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double c2 = 0;
      for (int k = 0; k < D; ++k) c2 += (view.velocity(i)[k] - mean[k]) * (view.velocity(i)[k] - mean[k]);
      m2 += c2;
      m4 += c2 * c2;
      m6 += c2 * c2 * c2;
    }
    m2 /= static_cast<double>(n);
    m4 /= static_cast<double>(n);
    m6 /= static_cast<double>(n);
    const double a2 = D / (D + 2.0) * m4 / (m2 * m2) - 1.0;
    const double r6 = D * D / ((D + 2.0) * (D + 4.0)) * m6 / (m2 * m2 * m2);
    T.push_back(view.mass() * m2 / D);
    A2.push_back(a2);
    A3.push_back(1.0 + 3.0 * a2 - r6);
    tau.push_back(view.tau());
    schedule_.advance();
  }
  std::vector<double> T, A2, A3, tau;

 private:
  SampleSchedule schedule_;
};

nlohmann::json blocked(const std::vector<double>& x) {
  const auto b = stats::blocking_analysis(x);
  return {{"mean", b.mean}, {"se", b.error()}, {"converged", b.converged}};
}

template <int D, class Thermostat>
dsmc::Simulation<D, dsmc::HardSphereKernel<D>, Thermostat> make(const Options& o, Thermostat th) {
  const th::Gas gas{D, o.n, 1.0, 1.0};
  dsmc::Parameters p;
  p.number_density = o.n;
  p.chi = th::contact_value(gas);
  p.restitution = o.r;
  p.seed = static_cast<std::uint64_t>(o.seed);
  return dsmc::Simulation<D, dsmc::HardSphereKernel<D>, Thermostat>(
      draw_velocities<D>(static_cast<std::size_t>(o.N), VelocityDistribution::gaussian, 1.0, 1.0, p.seed, 0), p,
      std::move(th));
}

template <int D>
nlohmann::json hcs(const Options& o) {
  auto sim = make<D>(o, NoThermostat<D>{});
  sim.run(StopCondition::at_tau(o.tau_relax));
  sim.reset_clock();
  SonineObserver<D> obs(SampleSchedule::linear(Clock::tau, 0.0, 1.0, static_cast<std::size_t>(o.tau)));
  sim.add_observer(obs);
  sim.run(StopCondition::at_tau(o.tau));
  std::vector<double> rate;
  for (std::size_t k = 1; k < obs.T.size(); ++k)
    rate.push_back(std::log(obs.T[k - 1] / obs.T[k]) / (obs.tau[k] - obs.tau[k - 1]));
  const auto s2 = th::second_sonine(D, o.r, th::SonineState::homogeneous_cooling);
  return {{"state", "hcs"},
          {"d", D},
          {"r", o.r},
          {"N", o.N},
          {"tau", o.tau},
          {"seed", o.seed},
          {"a2", blocked(obs.A2)},
          {"a3", blocked(obs.A3)},
          {"cooling_rate_per_collision", blocked(rate)},
          {"a2_vne", th::a2_linear(D, o.r, th::SonineState::homogeneous_cooling)},
          {"a2_bp", th::a2_nonlinear(D, o.r, th::SonineState::homogeneous_cooling)},
          {"a2_second_sonine", s2.a2},
          {"a3_second_sonine", s2.a3}};
}

template <int D, template <int> class Thermostat>
nlohmann::json wn_with(const Options& o) {
  const th::Gas gas{D, o.n, 1.0, 1.0};
  const double a2_vne = th::a2_linear(D, o.r, th::SonineState::white_noise);
  // A such that the first-Sonine Ts is 1.
  const double H = (1.0 - o.r * o.r) / D * (1.0 + 3.0 * a2_vne / 16.0) * th::collision_frequency_unit_temperature(gas);
  WhiteNoiseParameters kicks;
  kicks.A = 12.0 * H / (1.0 - 1.0 / static_cast<double>(o.N));
  kicks.noise = haff::md::config::parse_name<NoiseDistribution>(o.noise, "--noise");
  kicks.seed = static_cast<std::uint64_t>(o.seed);
  const th::SteadyState ss =
      th::steady_state(gas, o.r, th::WhiteNoiseHeating{kicks.A, 1.0 / 12.0, static_cast<long long>(o.N)});
  kicks.dt = o.dt * ss.mean_free_time;
  auto sim = make<D>(o, Thermostat<D>(kicks));
  sim.start_thermostat();
  sim.run(StopCondition::at_tau(o.tau_relax));
  sim.reset_clock();
  SonineObserver<D> obs(SampleSchedule::linear(Clock::tau, 0.0, 1.0, static_cast<std::size_t>(o.tau)));
  sim.add_observer(obs);
  sim.run(StopCondition::at_tau(o.tau));
  const auto s2 = th::second_sonine(D, o.r, th::SonineState::white_noise);
  return {{"state", "white_noise"},
          {"kick", o.kick},
          {"noise", o.noise},
          {"dt_mean_free_times", o.dt},
          {"d", D},
          {"r", o.r},
          {"N", o.N},
          {"tau", o.tau},
          {"seed", o.seed},
          {"Ts_over_theory", blocked([&] {
             std::vector<double> x;
             for (double t : obs.T) x.push_back(t / ss.Ts);
             return x;
           }())},
          {"a2", blocked(obs.A2)},
          {"a3", blocked(obs.A3)},
          {"a2_vne", a2_vne},
          {"a2_bp", th::a2_nonlinear(D, o.r, th::SonineState::white_noise)},
          {"a2_second_sonine", s2.a2},
          {"a3_second_sonine", s2.a3}};
}

template <int D>
nlohmann::json wn(const Options& o) {
  if (o.kick == "poisson") return wn_with<D, WhiteNoisePoisson>(o);
  return wn_with<D, WhiteNoise>(o);
}

// Velocity autocorrelation from `waits` waiting times 12 collisions apart (in a cooling gas the
// normalised C in the tau clock is stationary). C(lag) = <S(lag)/S(0)> is averaged over the
// waiting times first; reported are -ln C(lag)/lag, local rates between lags, and the integral of
// C over the lags (trapezoidal, to lag 12 where C < e^-7), i.e. 1/gamma_eff, against the first
// Sonine 1/gamma.
template <int D>
nlohmann::json vacf(const Options& o) {
  auto sim = make<D>(o, NoThermostat<D>{});
  sim.run(StopCondition::at_tau(o.tau_relax));
  sim.reset_clock();
  std::vector<double> lags;
  for (int k = 1; k <= 120; ++k) lags.push_back(0.1 * k);
  std::vector<stats::RunningStats> C(lags.size());
  stats::RunningStats integral;
  const auto N = static_cast<std::int64_t>(o.N);
  for (int w = 0; w < o.waits; ++w) {
    const double tw = 12.0 * w;
    VelocityAutocorrelationRecorder<D> obs(Clock::tau, {tw}, lags);
    sim.clear_observers();
    sim.add_observer(obs);
    sim.run(StopCondition::at_tau(12.0 * (w + 1)));
    double area = 0, prev_lag = 0, prev = 1;
    for (std::size_t k = 0; k < lags.size(); ++k) {
      const double c = obs.at(0, k)[1];  // Cbar = C(w, w + lag) / C(w, w)
      // The exact lag, 2 (C(w + lag) - C(w)) / N in collisions.
      const double lag = 2.0 *
                         static_cast<double>(run::collisions_at_tau(tw + lags[k], N) - run::collisions_at_tau(tw, N)) /
                         static_cast<double>(N);
      C[k].add(c);
      area += 0.5 * (c + prev) * (lag - prev_lag);
      prev = c;
      prev_lag = lag;
    }
    integral.add(area);
  }
  // -ln C at lag index k, and its standard error by the delta method.
  auto minus_ln = [&](std::size_t k) { return -std::log(C[k].mean()); };
  auto minus_ln_se = [&](std::size_t k) { return C[k].error() / C[k].mean(); };
  nlohmann::json profile = nlohmann::json::array(), rates = nlohmann::json::array();
  for (std::size_t k : {0u, 4u, 9u, 19u, 29u, 49u, 79u})
    profile.push_back(
        {{"lag", lags[k]}, {"minus_ln_C_over_lag", minus_ln(k) / lags[k]}, {"se", minus_ln_se(k) / lags[k]}});
  const std::vector<std::pair<std::size_t, std::size_t>> spans{{0, 4}, {4, 9}, {9, 19}, {19, 29}, {29, 49}, {49, 79}};
  for (const auto& [a, b] : spans)
    rates.push_back(
        {{"lag_from", lags[a]}, {"lag_to", lags[b]}, {"rate", (minus_ln(b) - minus_ln(a)) / (lags[b] - lags[a])}});
  const double gamma_theory = th::vacf_decay_rate(th::VacfModel::hard_spheres, D, o.r,
                                                  th::a2_linear(D, o.r, th::SonineState::homogeneous_cooling));
  return {{"state", "vacf"},
          {"d", D},
          {"r", o.r},
          {"N", o.N},
          {"waits", o.waits},
          {"seed", o.seed},
          {"profile", profile},
          {"local_rates", rates},
          {"integral", {{"mean", integral.mean()}, {"se", integral.error()}}},
          {"gamma_theory_first_sonine", gamma_theory},
          {"one_over_gamma_theory", 1.0 / gamma_theory}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DSMC studies behind docs/dsmc.md (one JSON object per run)", "haff-dsmc-study"};
  app.require_subcommand(1);
  auto o = std::make_shared<Options>();
  auto common = [&](CLI::App* c) {
    c->add_option("--d", o->d)->check(CLI::IsMember({2, 3}));
    c->add_option("--r", o->r)->check(CLI::Range(0.0, 1.0));
    c->add_option("--n", o->n);
    c->add_option("--N", o->N);
    c->add_option("--tau", o->tau);
    c->add_option("--tau-relax", o->tau_relax);
    c->add_option("--seed", o->seed);
  };
  auto* h = app.add_subcommand("hcs", "Homogeneous cooling state: a2, a3, cooling rate");
  common(h);
  auto* w = app.add_subcommand("wn", "White-noise steady state: Ts, a2, a3");
  common(w);
  w->add_option("--kick", o->kick)->check(CLI::IsMember({"global", "poisson"}));
  w->add_option("--noise", o->noise)->check(CLI::IsMember({"uniform", "gaussian"}));
  w->add_option("--dt", o->dt, "Kick interval in mean free times");
  auto* v = app.add_subcommand("vacf", "Velocity autocorrelation: local rates and integral");
  common(v);
  v->add_option("--waits", o->waits);
  CLI11_PARSE(app, argc, argv);
  nlohmann::json j;
  const bool three = o->d == 3;
  if (h->parsed()) j = three ? hcs<3>(*o) : hcs<2>(*o);
  if (w->parsed()) j = three ? wn<3>(*o) : wn<2>(*o);
  if (v->parsed()) j = three ? vacf<3>(*o) : vacf<2>(*o);
  std::cout << j.dump() << std::endl;
  return 0;
}
