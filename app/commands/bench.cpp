// `haff bench engine`: the standard end-to-end throughput benchmark of the event-driven engine.
// Random (or, when too dense, lattice) placement at temperature T0 = 1, a short elastic
// equilibration that is not timed, then free cooling at restitution r for --tau collisions per
// particle, timed. Prints one JSON object (with --json) or a readable line. The benchmark is a run
// configuration built and started by the run driver (app/commands/bench_run.hpp), so --scheme
// auto (the default) takes the scheme `haff run` takes, and --rule the rule with its parameters:
// rough spheres equilibrate smooth and without spin (beta = -1) and start the timed phase at --r
// and --beta; viscoelastic spheres equilibrate at b = 0 and start it at --b (r is then the
// impact-speed law's, not --r). --set gives any other key (production.t_c of the TC rule, say).
//
// collisions_per_s is per CPU second of this process (the unit of the anchor figures in the
// engine's documentation); collisions_per_wall_s is per wall-clock second. On a shared machine
// the two differ by the time the process waited for a core.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/bench_dsmc.hpp"
#include "app/commands/bench_dsmc_study.hpp"
#include "app/commands/bench_dt_study.hpp"
#include "app/commands/bench_progress.hpp"
#include "app/commands/bench_run.hpp"
#include "app/commands/bench_thermostat.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/process_stats.hpp"
#include "md/common/scheme_stats.hpp"
#include "md/init/initial_state.hpp"
#include "md/init/placement.hpp"

namespace haff::app {

namespace {

struct EngineBenchOptions {
  int d = 3;
  std::size_t N = 100000;
  double n = 0.0;
  double phi = 0.0;
  double r = 0.9;
  double tau = 10.0;
  double equilibration_tau = 2.0;
  std::uint64_t seed = 1;
  double cell_edge = 0.0;
  double reorder = -1.0;
  std::string scheme = "auto";
  double window = 0.0;
  std::string rule = "constant";
  double beta = 0.5;  // rough: tangential restitution of the timed phase
  double q = 0.4;     // rough: moment of inertia I = q m sigma^2 / 4
  double b = 0.1;     // viscoelastic: material constant of the timed phase
  std::vector<std::string> sets;
  bool json = false;
};

// The benchmark as a run configuration: free cooling of N particles at density n from T0 = 1, the
// rule's parameters from the options, placed at random unless that is too dense.
md::config::RunConfig engine_bench_config(const EngineBenchOptions& o) {
  if ((o.n > 0.0) == (o.phi > 0.0)) throw std::invalid_argument("give exactly one of --n and --phi");
  if (o.window < 0.0) throw std::invalid_argument(fmt::format("--window must be >= 0, got {}", o.window));
  md::config::SystemConfig system;
  system.d = o.d;
  system.N = static_cast<std::int64_t>(o.N);
  system.n = o.n > 0.0 ? o.n
                       : (o.d == 3 ? md::number_density_for_packing_fraction<3>(o.phi, 1.0)
                                   : md::number_density_for_packing_fraction<2>(o.phi, 1.0));
  const bool lattice = md::beyond_random_placement_limit(o.d, system.packing_fraction());
  const std::string toml = fmt::format(
      "[system]\nd = {}\nN = {}\nn = {}\nseed = {}\nsolver = \"edmd\"\n[initial]\nplacement = \"{}\"\n"
      "[equilibration]\ntau = {}\n[production]\nrule = \"{}\"\ntau_max = {}\n[engine]\nscheme = \"{}\"\n"
      "[sampling]\ntau_w = []\n[sampling.tau]\nspacing = \"none\"\n",
      o.d, o.N, md::config::format_real(*system.n), o.seed, lattice ? "lattice" : "random",
      md::config::format_real(o.equilibration_tau), o.rule, md::config::format_real(o.tau), o.scheme);
  auto overrides = rule_overrides(o.rule, {{"production.r", o.r},
                                           {"production.beta", o.beta},
                                           {"system.inertia_q", o.q},
                                           {"production.viscoelastic_b", o.b}});
  overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
  return bench_configuration(toml, overrides);
}

// The engine as the run driver builds it, with the benchmark's tuning options, which no
// configuration key sets (without them: exactly the run driver's build).
template <class Sim>
std::unique_ptr<Sim> build_engine(const md::config::RunConfig& c, const EngineBenchOptions& o) {
  using Ops = md::run::SolverOps<Sim>;
  if (o.cell_edge == 0.0 && o.reorder < 0.0 && o.window == 0.0) return Ops::build(c, 0);
  constexpr int D = Ops::dimension;
  auto init = md::run::engine_initial_state<D>(c, 0);
  auto rule = md::run::make_rule<typename Sim::rule_type>(c);
  auto thermostat = md::run::make_thermostat<typename Sim::thermostat_type>(c, 0);
  md::EngineOptions opt;
  if constexpr (md::scheme_name<Sim> == "windows") {
    md::windows::WindowOptions w;
    w.cell_edge = o.cell_edge;
    w.window_mean_free_times = o.window;
    if (o.reorder >= 0.0) w.reorder_every_windows = static_cast<std::uint32_t>(o.reorder);  // every this many windows
    return std::make_unique<Sim>(init, std::move(rule), std::move(thermostat), opt, w);
  } else {
    opt.cell_edge = o.cell_edge;
    if (o.reorder >= 0.0) opt.reorder_events_per_particle = o.reorder;
    return std::make_unique<Sim>(init, std::move(rule), std::move(thermostat), opt);
  }
}

template <class Sim>
nlohmann::json bench_engine(const md::config::RunConfig& c, const EngineBenchOptions& o) {
  using namespace haff::md;
  constexpr int D = run::SolverOps<Sim>::dimension;
  const auto N = static_cast<std::size_t>(c.system.N);
  std::unique_ptr<Sim> owner = build_engine<Sim>(c, o);
  Sim& engine = *owner;
  BenchProgress progress("engine");
  equilibrate_and_start_production(
      engine, c, [&](Sim& sim, double tau) { progress.run_to_tau(sim, N, tau, "elastic equilibration"); });

  constexpr bool windowed = md::scheme_name<Sim> == "windows";
  const auto before = engine.scheme_stats();
  const bool phase_peak = reset_peak_rss();
  const double cpu0 = process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  progress.run_to_tau(engine, N, *c.production.tau_max, "timed");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = process_cpu_seconds() - cpu0;

  const Counters& k = engine.counters();
  const auto coll = static_cast<double>(k.collisions);
  const auto ev = static_cast<double>(k.events);
  const std::uint64_t rss = peak_rss_bytes();
  const auto stats = engine.scheme_stats();
  nlohmann::json j = {
      {"benchmark", "engine"},
      {"scheme", stats.scheme},
      {"d", D},
      {"N", N},
      {"n", c.system.number_density()},
      {"phi", c.system.packing_fraction()},
      {"rule", c.production.rule.name()},
      {"placement", config::name(c.initial.placement)},
      {"equilibration_tau", c.equilibration.tau},
      {"cell_edge", stats.cell_edge},
      {"collisions", k.collisions},
      {"events", k.events},
      {"crossings", k.crossings},
      {"invalid_collisions", k.invalid_collisions},
      {"tau", engine.tau()},
      {"time", engine.time()},
      {"T", engine.view().temperature()},
      {"wall_s", wall},
      {"cpu_s", cpu},
      {"collisions_per_s", coll / cpu},
      {"collisions_per_wall_s", coll / wall},
      {"events_per_s", ev / cpu},
      {"ns_per_collision", 1e9 * cpu / coll},
      {"ns_per_event", 1e9 * cpu / ev},
      {"engine_bytes_per_particle", static_cast<double>(engine.memory_bytes()) / static_cast<double>(N)},
      {"peak_rss_bytes", rss},
      {"peak_rss_scope", phase_peak ? "timed phase" : "whole process"},
      {"peak_rss_bytes_per_particle", static_cast<double>(rss) / static_cast<double>(N)}};
  // The rule's parameters in production, by their keys' last names (r, beta, inertia_q, ...).
  using Rule = typename Sim::rule_type;
  const RuleParameters p = run::rule_parameters<Rule>(c, true);
  for (const ParameterKey& key : Rule::keys) j[std::string(key.path.substr(key.path.rfind('.') + 1))] = p[key];
  if constexpr (windowed) {
    // Where the windowed scheme's time goes: window starts (binning and all-pairs tests) against
    // the events in mid-window.
    const double rebuild = stats.rebuild_seconds - before.rebuild_seconds;
    j["window_mean_free_times"] = o.window > 0.0 ? o.window : md::windows::default_window_mean_free_times;
    j["windows"] = stats.windows - before.windows;
    j["reboxes"] = stats.reboxes - before.reboxes;
    j["pair_tests_per_collision"] = static_cast<double>(stats.pair_tests - before.pair_tests) / coll;
    j["filter_tests_per_collision"] = static_cast<double>(stats.filter_tests - before.filter_tests) / coll;
    j["rebuild_fraction"] = cpu > 0.0 ? rebuild / cpu : 0.0;
  }
  return j;
}

// The engine and scheme `haff run` would choose for the configuration (md/run/engine_types.hpp).
nlohmann::json bench_engine(const EngineBenchOptions& o) {
  const md::config::RunConfig c = engine_bench_config(o);
  return md::run::dispatch(c, [&]<int D, class Rule, class Thermostat>() -> nlohmann::json {
    if constexpr (Thermostat::has_global_actions || Thermostat::has_particle_events) {
      throw std::invalid_argument("haff bench engine times free cooling; haff bench thermostat times a thermostat");
    } else {
      if (md::run::uses_windows(c)) return bench_engine<md::windows::Engine<D, Rule, Thermostat>>(c, o);
      return bench_engine<md::Engine<D, Rule, Thermostat>>(c, o);
    }
  });
}

void print(const nlohmann::json& j, bool json) {
  if (json) {
    std::cout << j.dump() << '\n';
    return;
  }
  for (const auto& [key, value] : j.items()) std::cout << fmt::format("{:<28} {}\n", key, value.dump());
}

}  // namespace

void register_bench(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "End-to-end throughput benchmarks");
  bench->require_subcommand(1);

  auto eo = std::make_shared<EngineBenchOptions>();
  auto* eng = bench->add_subcommand("engine", "Free-cooling throughput of the event-driven engine");
  eng->add_option("--d", eo->d, "Dimension (2 or 3)")->check(CLI::IsMember({2, 3}));
  eng->add_option("--N", eo->N, "Number of particles")->check(CLI::Range(std::size_t{2}, std::size_t{1} << 31));
  eng->add_option("--n", eo->n, "Number density (sigma = 1)");
  eng->add_option("--phi", eo->phi, "Packing fraction (alternative to --n)");
  eng->add_option("--r", eo->r, "Restitution coefficient of the timed phase");
  eng->add_option("--tau", eo->tau, "Collisions per particle in the timed phase");
  eng->add_option("--equilibrate", eo->equilibration_tau, "Elastic collisions per particle before timing");
  eng->add_option("--seed", eo->seed, "Random seed");
  eng->add_option("--cell-edge", eo->cell_edge, "Cell edge (0: chosen for the density)");
  eng->add_option(
      "--reorder", eo->reorder,
      "Sort particles by cell every this many events per particle (windows: every this many windows; 0: never)");
  eng->add_option("--scheme", eo->scheme,
                  "Engine scheme: auto (as haff run chooses, engine.scheme), cells (cell crossings) or windows "
                  "(crossing-free windows)")
      ->capture_default_str()
      ->check(CLI::IsMember(md::config::enum_names<md::config::EngineScheme>()));
  eng->add_option("--window", eo->window, "windows: window length in mean free times (0: the default)");
  eng->add_option("--rule", eo->rule, "Collision rule (production.rule)")
      ->capture_default_str()
      ->check(CLI::IsMember(md::config::enum_names<md::config::CollisionRule>()));
  eng->add_option("--beta", eo->beta, "rough: tangential restitution of the timed phase (production.beta)");
  eng->add_option("--q", eo->q, "rough: moment of inertia in units of m sigma^2 / 4 (system.inertia_q)");
  eng->add_option("--b", eo->b, "viscoelastic: material constant of the timed phase (production.viscoelastic_b)");
  eng->add_option("--set", eo->sets, "Set a configuration key of the benchmark's run (key=value), e.g. production.t_c");
  eng->add_flag("--json", eo->json, "Print one JSON object");
  eng->callback([eo] {
    if (eo->n == 0.0 && eo->phi == 0.0) eo->n = 0.02;
    print(bench_engine(*eo), eo->json);
  });

  register_bench_thermostat(*bench);
  register_bench_dsmc(*bench);
  register_bench_dt_study(*bench);
  register_bench_dsmc_study(*bench);
}

}  // namespace haff::app
