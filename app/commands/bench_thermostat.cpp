// `haff bench thermostat`: the cost of the white-noise thermostat at the paper's parameters.
//
// The heated run starts from a Maxwellian at the closed-form steady temperature Ts
// (md/thermostats/defaults.hpp) rather than cooling from T0 = 1, so that it is in the steady
// state from the start (it relaxes for --relax collisions per particle before timing); the free
// run starts from the same state without thermostat, so both are timed at the same temperature.
// Reported: the CPU time of a global kick per particle (positions brought to the kick time,
// noise drawn and added, momentum summed; the subtraction of the centre-of-mass velocity is fused
// into the next pass), of the prediction of every particle's events that follows (with the
// centre-of-mass subtraction), of one streaming read pass over the particle blocks for reference,
// and the cost per collision with and without the thermostat. --scheme windows times the windowed
// engine (md/edmd/windows/), whose window ends at every kick, so the kick's pass is the window
// rebuild; it reports the cost per collision only.
#include "app/commands/bench_thermostat.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/bench_progress.hpp"
#include "app/commands/process_stats.hpp"
#include "md/edmd/instances.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/thermostats/defaults.hpp"

namespace haff::app {

namespace {

struct ThermostatBenchOptions {
  int d = 3;
  std::size_t N = 500000;
  double n = 0.02;
  double r = 0.8;
  double A = 0.001;
  double dt = 0.0;  // 0: the default (md/thermostats/defaults.hpp)
  double tau = 5.0;
  double relax = 1.0;
  std::uint64_t seed = 1;
  std::string scheme = "cells";
  bool json = false;
};

// The engine of --scheme, heated or free.
template <int D, class Thermostat, bool windowed>
using BenchEngine = std::conditional_t<windowed, md::windows::Engine<D, md::ConstantRestitution, Thermostat>,
                                       md::Engine<D, md::ConstantRestitution, Thermostat>>;

template <int D, bool windowed>
nlohmann::json bench_thermostat(const ThermostatBenchOptions& o) {
  using namespace haff::md;
  namespace defaults = haff::md::thermostat_defaults;
  if (!(o.r > 0.0 && o.r < 1.0)) throw std::invalid_argument(fmt::format("--r must lie in (0, 1), got {}", o.r));
  const double Ts = defaults::steady_temperature(D, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const double tmf = defaults::mean_free_time_at_steady_state(D, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const double dt = o.dt > 0.0 ? o.dt : defaults::dt(D, o.n, 1.0, 1.0, o.r, o.A, o.N);
  const auto init = make_initial_state<D>(o.N, o.n, Placement::random, Ts, o.seed);

  WhiteNoiseParameters p;
  p.A = o.A;
  p.dt = dt;
  p.seed = o.seed;
  nlohmann::json out;
  BenchProgress progress("thermostat");
  {
    BenchEngine<D, WhiteNoise<D>, windowed> heated(init, ConstantRestitution(o.r), WhiteNoise<D>(p));
    heated.start_thermostat();
    progress.run_to_tau(heated, o.N, o.relax, "heated, relaxing");
    [[maybe_unused]] const auto stats0 = heated.scheme_stats();
    const double c0 = heated.counters().collisions;
    const double cpu0 = process_cpu_seconds();
    progress.run_to_tau(heated, o.N, o.relax + o.tau, "heated, timed");
    const double cpu = process_cpu_seconds() - cpu0;
    const double coll = static_cast<double>(heated.counters().collisions) - c0;
    out["collisions_per_s_heated"] = coll / cpu;
    if constexpr (!windowed) {
      const auto tm = heated.scheme_stats();
      const auto kicks = tm.timed_global_actions - stats0.timed_global_actions;
      const double kick_s = tm.kick_seconds - stats0.kick_seconds;
      const double predict_s = tm.predict_seconds - stats0.predict_seconds;
      const double per_kick = 1e9 / (static_cast<double>(kicks) * static_cast<double>(o.N));
      out["kicks"] = kicks;
      out["kick_ns_per_particle"] = kick_s * per_kick;
      out["predict_after_kick_ns_per_particle"] = predict_s * per_kick;
      out["global_action_share_of_cpu"] = (kick_s + predict_s) / cpu;
    } else {
      out["kicks"] = heated.counters().global_actions;
    }
    out["T_heated"] = heated.view().temperature();
    // Reference: one streaming read pass over the particle blocks (the kinetic energy).
    const double s0 = process_cpu_seconds();
    double sink = 0.0;
    for (int k = 0; k < 10; ++k) sink += heated.view().kinetic_energy();
    out["stream_read_ns_per_particle"] = 1e9 * (process_cpu_seconds() - s0) / (10.0 * static_cast<double>(o.N));
    out["kinetic_energy"] = sink / 10.0;
  }
  {
    BenchEngine<D, NoThermostat<D>, windowed> free(init, ConstantRestitution(o.r));
    progress.run_to_tau(free, o.N, o.relax, "free, relaxing");
    const double c0 = free.counters().collisions;
    const double cpu0 = process_cpu_seconds();
    progress.run_to_tau(free, o.N, o.relax + o.tau, "free, timed");
    const double cpu = process_cpu_seconds() - cpu0;
    out["collisions_per_s_free"] = (static_cast<double>(free.counters().collisions) - c0) / cpu;
  }
  out["heated_over_free_cost"] =
      out["collisions_per_s_free"].get<double>() / out["collisions_per_s_heated"].get<double>();
  out["benchmark"] = "thermostat";
  out["scheme"] = windowed ? "windows" : "cells";
  out["d"] = D;
  out["N"] = o.N;
  out["n"] = o.n;
  out["r"] = o.r;
  out["A"] = o.A;
  out["dt"] = dt;
  out["dt_over_mean_free_time"] = dt / tmf;
  out["Ts_closed_form"] = Ts;
  out["start"] = "Maxwellian at the closed-form Ts (steady state), relaxed before timing";
  out["tau_timed"] = o.tau;
  out["peak_rss_bytes"] = peak_rss_bytes();
  return out;
}

}  // namespace

void register_bench_thermostat(CLI::App& bench) {
  auto o = std::make_shared<ThermostatBenchOptions>();
  auto* cmd =
      bench.add_subcommand("thermostat", "Cost of the white-noise thermostat (kick, re-prediction, per collision)");
  cmd->add_option("--d", o->d, "Dimension (2 or 3)")->check(CLI::IsMember({2, 3}));
  cmd->add_option("--N", o->N, "Number of particles")->check(CLI::Range(std::size_t{2}, std::size_t{1} << 31));
  cmd->add_option("--n", o->n, "Number density (sigma = 1)");
  cmd->add_option("--r", o->r, "Restitution coefficient");
  cmd->add_option("--A", o->A, "Noise strength");
  cmd->add_option("--dt", o->dt, "Kick interval (0: the default, a fraction of the mean free time at Ts)");
  cmd->add_option("--tau", o->tau, "Collisions per particle timed");
  cmd->add_option("--relax", o->relax, "Collisions per particle before timing");
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->add_option("--scheme", o->scheme, "Engine scheme: cells (cell crossings) or windows (crossing-free windows)")
      ->check(CLI::IsMember({"cells", "windows"}));
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    const bool w = o->scheme == "windows";
    const auto j = o->d == 3 ? (w ? bench_thermostat<3, true>(*o) : bench_thermostat<3, false>(*o))
                             : (w ? bench_thermostat<2, true>(*o) : bench_thermostat<2, false>(*o));
    if (o->json) {
      std::cout << j.dump() << '\n';
    } else {
      for (const auto& [key, value] : j.items()) std::cout << fmt::format("{:<36} {}\n", key, value.dump());
    }
  });
}

}  // namespace haff::app
