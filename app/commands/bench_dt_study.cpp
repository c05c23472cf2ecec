// `haff bench dt-study`: the convergence study of the white-noise thermostat's kick interval dt
// (paper/dt_study.md; driven by paper/scripts/dt_study.py). For each dt, R realisations start
// from an equilibrated Maxwellian at T0, cool under the thermostat to the steady state, and
// measure, in the collision clock:
//  - T(tau)/Ts during the transient (every tau = 1 up to --transient),
//  - the steady T/Ts and a2 = d/(d+2) <w^4>/<w^2>^2 - 1 (w: velocity in the centre-of-mass frame),
//    averaged every tau = 1 over [--transient, --transient + --steady],
//  - the normalised velocity autocorrelation Cbar(lag) = <w(tau_w).w(tau_w + lag)>/<w(tau_w)^2>,
//    averaged over waiting times tau_w every --lag-max in the steady window.
// One JSON line per dt, with the mean over realisations and its standard error.
#include "app/commands/bench_dt_study.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/bench_progress.hpp"
#include "md/config/config.hpp"
#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/thermostats/defaults.hpp"
#include "theory/closed_form/sonine.hpp"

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
};

// Samples for one realisation: transient T, steady moments, and the autocorrelation.
class StudyObserver final : public md::Observer<3> {
 public:
  StudyObserver(const StudyOptions& o, double Ts) : o_(o), Ts_(Ts) {
    lags_ = static_cast<std::size_t>(std::llround(o.lag_max / o.lag_step));
    c_sum_.assign(lags_ + 1, 0.0);
  }
  double next_tau() const override { return std::min(next_moment_, next_lag_); }
  void sample(const md::View<3>& v, md::Clock) override {
    const double tau = v.tau();
    const auto w = centre_of_mass_velocities(v);
    if (next_moment_ <= tau) {
      double s2 = 0, s4 = 0;
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double w2 = w[3 * i] * w[3 * i] + w[3 * i + 1] * w[3 * i + 1] + w[3 * i + 2] * w[3 * i + 2];
        s2 += w2;
        s4 += w2 * w2;
      }
      const double n = static_cast<double>(v.size());
      const double m2 = s2 / n, m4 = s4 / n;
      if (next_moment_ < o_.transient) {
        transient_T.push_back(m2 / 3.0 / Ts_);
      } else {
        T_sum += m2 / 3.0 / Ts_;
        a2_sum += 3.0 / 5.0 * m4 / (m2 * m2) - 1.0;
        ++moments;
      }
      next_moment_ += 1.0;
      if (next_moment_ > o_.transient + o_.steady) next_moment_ = std::numeric_limits<double>::infinity();
    }
    if (next_lag_ <= tau) {
      if (lag_index_ == 0) start_series(w);
      double c = 0.0;
      for (std::size_t k = 0; k < w.size(); ++k) c += reference_[k] * w[k];
      c_sum_[lag_index_] += c / norm_;
      if (++lag_index_ > lags_) {
        // The series ends where the next begins: its lag 0 is this very state.
        ++waiting_times;
        if (tau_w_ + o_.lag_max + o_.lag_max > o_.transient + o_.steady) {
          next_lag_ = std::numeric_limits<double>::infinity();
          return;
        }
        tau_w_ += o_.lag_max;
        start_series(w);
        c_sum_[0] += 1.0;
        lag_index_ = 1;
      }
      next_lag_ = tau_w_ + o_.lag_step * static_cast<double>(lag_index_);
    }
  }
  void start_series(const std::vector<double>& w) {
    reference_ = w;
    norm_ = 0.0;
    for (double c : w) norm_ += c * c;
  }
  std::vector<double> transient_T;
  double T_sum = 0, a2_sum = 0;
  int moments = 0, waiting_times = 0;
  [[nodiscard]] std::vector<double> autocorrelation() const {
    std::vector<double> c(c_sum_.size());
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = c_sum_[k] / waiting_times;
    return c;
  }

 private:
  // Velocities by identity, in the centre-of-mass frame.
  static std::vector<double> centre_of_mass_velocities(const md::View<3>& v) {
    std::vector<double> w = v.velocities_by_id();
    const auto P = v.momentum();
    const double n = static_cast<double>(v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      for (int k = 0; k < 3; ++k) w[3 * i + k] -= P[k] / (n * v.mass());
    return w;
  }
  const StudyOptions& o_;
  double Ts_;
  std::size_t lags_;
  double next_moment_ = 0.0;
  double tau_w_ = 0.0;
  double next_lag_ = 0.0;
  std::size_t lag_index_ = 0;
  std::vector<double> reference_, c_sum_;
  double norm_ = 1.0;

 public:
  void start_lags_at(double tau_w) {
    tau_w_ = tau_w;
    next_lag_ = tau_w;
  }
};

struct MeanSe {
  double mean = 0, se = 0;
};
MeanSe mean_se(const std::vector<double>& x) {
  MeanSe m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double s2 = 0;
  for (double v : x) s2 += (v - m.mean) * (v - m.mean);
  m.se = x.size() > 1 ? std::sqrt(s2 / static_cast<double>(x.size() - 1) / static_cast<double>(x.size())) : 0.0;
  return m;
}

nlohmann::json run_dt(const StudyOptions& o, double fraction) {
  using namespace haff::md;
  namespace defaults = haff::md::thermostat_defaults;
  const double Ts = defaults::steady_temperature(3, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const double tmf = defaults::mean_free_time_at_steady_state(3, o.n, 1.0, 1.0, o.r, o.A, o.N);
  WhiteNoiseParameters p;
  p.A = o.A;
  p.dt = fraction * tmf;
  p.noise = md::config::parse_name<md::NoiseDistribution>(o.noise, "--noise");
  p.seed = o.seed;
  std::vector<double> T, a2;
  std::vector<std::vector<double>> transient, acf;
  BenchProgress progress("dt-study");
  for (int real = 0; real < o.realisations; ++real) {
    p.realisation = static_cast<std::uint32_t>(real);
    Engine<3, ConstantRestitution, WhiteNoise<3>> e(
        make_initial_state<3>(o.N, o.n, Placement::random, o.T0, o.seed, static_cast<std::uint64_t>(real)),
        ConstantRestitution(1.0), WhiteNoise<3>(p));
    const std::string which = fmt::format("dt = {:g}, realisation {} of {}", p.dt, real + 1, o.realisations);
    progress.run_to_tau(e, o.N, o.equilibrate, which + ", equilibration");  // the paper's elastic equilibration
    e.reset_clock();
    e.rule().set_restitution(o.r);
    e.start_thermostat();
    StudyObserver obs(o, Ts);
    obs.start_lags_at(o.transient);
    e.add_observer(obs);
    progress.run_to_tau(e, o.N, o.transient + o.steady, which);
    T.push_back(obs.T_sum / obs.moments);
    a2.push_back(obs.a2_sum / obs.moments);
    transient.push_back(obs.transient_T);
    acf.push_back(obs.autocorrelation());
  }
  auto column = [](const std::vector<std::vector<double>>& rows) {
    nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array();
    for (std::size_t k = 0; k < rows.front().size(); ++k) {
      std::vector<double> c;
      for (const auto& row : rows) c.push_back(row[k]);
      const MeanSe m = mean_se(c);
      mean.push_back(m.mean);
      se.push_back(m.se);
    }
    return std::make_pair(mean, se);
  };
  const MeanSe mT = mean_se(T), ma = mean_se(a2);
  const auto [tr_mean, tr_se] = column(transient);
  const auto [c_mean, c_se] = column(acf);
  nlohmann::json lags = nlohmann::json::array();
  for (std::size_t k = 0; k < c_mean.size(); ++k) lags.push_back(o.lag_step * static_cast<double>(k));
  return {{"dt_over_mean_free_time", fraction},
          {"dt", p.dt},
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
          {"lag_tau", lags},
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
  cmd->add_option("--noise", o->noise, "uniform or gaussian");
  cmd->add_option("--realisations", o->realisations, "Realisations per dt");
  cmd->add_option("--equilibrate", o->equilibrate, "Elastic collisions per particle first");
  cmd->add_option("--transient", o->transient, "Collisions per particle before the steady window");
  cmd->add_option("--steady", o->steady, "Collisions per particle in the steady window");
  cmd->add_option("--lag-max", o->lag_max, "Largest autocorrelation lag (collisions per particle)");
  cmd->add_option("--lag-step", o->lag_step, "Autocorrelation lag step");
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->callback([o] {
    std::stringstream ss(o->fractions);
    std::string item;
    while (std::getline(ss, item, ',')) std::cout << run_dt(*o, std::stod(item)).dump() << std::endl;
  });
}

}  // namespace haff::app
