// `haff bench engine`: the standard end-to-end throughput benchmark of the event-driven engine.
// Random (or, when too dense, lattice) placement at temperature T0 = 1, a short elastic
// equilibration that is not timed, then free cooling at restitution r for --tau collisions per
// particle, timed. Prints one JSON object (with --json) or a readable line. --rule rough or
// viscoelastic times the other collision rules: rough spheres equilibrate smooth and without spin
// (beta = -1) and start the timed phase at --r and --beta; viscoelastic spheres equilibrate at b = 0
// and start it at --b (r is then the impact-speed law's, not --r).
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

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/bench_dsmc.hpp"
#include "app/commands/bench_dsmc_study.hpp"
#include "app/commands/bench_dt_study.hpp"
#include "app/commands/bench_progress.hpp"
#include "app/commands/bench_thermostat.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/process_stats.hpp"
#include "md/common/scheme_stats.hpp"
#include "md/edmd/instances.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/init/initial_state.hpp"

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
  std::string scheme = "cells";
  double window = 0.0;
  std::string rule = "constant";
  double beta = 0.5;  // rough: tangential restitution of the timed phase
  double q = 0.4;     // rough: moment of inertia I = q m sigma^2 / 4
  double b = 0.1;     // viscoelastic: material constant of the timed phase
  bool json = false;
};

// The rule's parameters: elastic (and smooth) for the equilibration, or those of the timed phase.
[[nodiscard]] md::RuleParameters bench_rule_parameters(const EngineBenchOptions& o, bool timed) {
  md::RuleParameters p;
  p.inertia_q = o.q;
  if (timed) {
    p.r = o.r;
    p.beta = o.beta;
    p.viscoelastic_b = o.b;
  }
  return p;
}

// The engine of --scheme: the cell engine (md/edmd/engine.hpp) or the windowed one (md/edmd/windows/).
template <int D, class EngineType>
std::unique_ptr<EngineType> make_bench_engine(const EngineBenchOptions& o, const md::InitialState<D>& init) {
  using Rule = typename EngineType::rule_type;
  md::EngineOptions opt;
  const Rule rule(bench_rule_parameters(o, false));
  if constexpr (md::scheme_name<EngineType> == "cells") {
    opt.cell_edge = o.cell_edge;
    if (o.reorder >= 0.0) opt.reorder_events_per_particle = o.reorder;
    return std::make_unique<EngineType>(init, rule, md::NoThermostat<D>{}, opt);
  } else {
    md::windows::WindowOptions w;
    w.cell_edge = o.cell_edge;
    w.window_mean_free_times = o.window;
    if (o.reorder >= 0.0) w.reorder_every_windows = static_cast<std::uint32_t>(o.reorder);  // every this many windows
    return std::make_unique<EngineType>(init, rule, md::NoThermostat<D>{}, opt, w);
  }
}

template <int D, class EngineType>
nlohmann::json bench_engine(const EngineBenchOptions& o) {
  using namespace haff::md;
  if (!(o.r > 0.0 && o.r <= 1.0)) throw std::invalid_argument(fmt::format("--r must lie in (0, 1], got {}", o.r));
  if (!(o.tau > 0.0)) throw std::invalid_argument(fmt::format("--tau must be positive, got {}", o.tau));
  if ((o.n > 0.0) == (o.phi > 0.0)) throw std::invalid_argument("give exactly one of --n and --phi");
  if (o.window < 0.0) throw std::invalid_argument(fmt::format("--window must be >= 0, got {}", o.window));
  const double n = o.n > 0.0 ? o.n : number_density_for_packing_fraction<D>(o.phi, 1.0);
  const auto box = cubic_box_for_density<D>(o.N, n);
  const double phi = packing_fraction<D>(box, o.N, 1.0);
  const Placement placement = !md::beyond_random_placement_limit(D, phi) ? Placement::random : Placement::lattice;
  std::unique_ptr<EngineType> owner = make_bench_engine<D, EngineType>(
      o, make_initial_state<D>(box, o.N, 1.0, 1.0, placement, VelocityDistribution::gaussian, 1.0, o.seed, 0));
  EngineType& engine = *owner;
  BenchProgress progress("engine");
  progress.run_to_tau(engine, o.N, o.equilibration_tau, "elastic equilibration");
  engine.reset_clock();
  if constexpr (requires { engine.rule().set_production_parameters(RuleParameters{}); }) {
    engine.rule().set_production_parameters(bench_rule_parameters(o, true));
  } else {
    engine.rule().set_restitution(o.r);
  }

  constexpr bool windowed = md::scheme_name<EngineType> == "windows";
  const auto before = engine.scheme_stats();
  const bool phase_peak = reset_peak_rss();
  const double cpu0 = process_cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  progress.run_to_tau(engine, o.N, o.tau, "timed");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = process_cpu_seconds() - cpu0;

  const Counters& c = engine.counters();
  const auto coll = static_cast<double>(c.collisions);
  const auto ev = static_cast<double>(c.events);
  const std::uint64_t rss = peak_rss_bytes();
  const auto stats = engine.scheme_stats();
  nlohmann::json j = {
      {"benchmark", "engine"},
      {"scheme", stats.scheme},
      {"d", D},
      {"N", o.N},
      {"n", n},
      {"phi", phi},
      {"r", o.r},
      {"rule", o.rule},
      {"placement", placement == Placement::random ? "random" : "lattice"},
      {"equilibration_tau", o.equilibration_tau},
      {"cell_edge", stats.cell_edge},
      {"collisions", c.collisions},
      {"events", c.events},
      {"crossings", c.crossings},
      {"invalid_collisions", c.invalid_collisions},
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
      {"engine_bytes_per_particle", static_cast<double>(engine.memory_bytes()) / static_cast<double>(o.N)},
      {"peak_rss_bytes", rss},
      {"peak_rss_scope", phase_peak ? "timed phase" : "whole process"},
      {"peak_rss_bytes_per_particle", static_cast<double>(rss) / static_cast<double>(o.N)}};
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
  if (o.rule == "rough") {
    j["beta"] = o.beta;
    j["inertia_q"] = o.q;
  }
  if (o.rule == "viscoelastic") j["viscoelastic_b"] = o.b;
  return j;
}

template <int D, class Rule>
nlohmann::json bench_engine_rule(const EngineBenchOptions& o) {
  if (o.scheme == "windows") return bench_engine<D, md::windows::Engine<D, Rule>>(o);
  return bench_engine<D, md::Engine<D, Rule>>(o);
}
template <int D>
nlohmann::json bench_engine_scheme(const EngineBenchOptions& o) {
  if (o.rule == "rough") return bench_engine_rule<D, md::RoughSpheres<D>>(o);
  if (o.rule == "viscoelastic") return bench_engine_rule<D, md::ViscoelasticRestitution>(o);
  return bench_engine_rule<D, md::ConstantRestitution>(o);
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
  eng->add_option("--scheme", eo->scheme, "Engine scheme: cells (cell crossings) or windows (crossing-free windows)")
      ->check(CLI::IsMember({"cells", "windows"}));
  eng->add_option("--window", eo->window, "windows: window length in mean free times (0: the default)");
  eng->add_option("--rule", eo->rule, "Collision rule: constant, rough or viscoelastic")
      ->check(CLI::IsMember({"constant", "rough", "viscoelastic"}));
  eng->add_option("--beta", eo->beta, "rough: tangential restitution of the timed phase")->check(CLI::Range(-1.0, 1.0));
  eng->add_option("--q", eo->q, "rough: moment of inertia in units of m sigma^2 / 4")->check(CLI::PositiveNumber);
  eng->add_option("--b", eo->b, "viscoelastic: material constant of the timed phase")->check(CLI::NonNegativeNumber);
  eng->add_flag("--json", eo->json, "Print one JSON object");
  eng->callback([eo] {
    if (eo->n == 0.0 && eo->phi == 0.0) eo->n = 0.02;
    print(eo->d == 3 ? bench_engine_scheme<3>(*eo) : bench_engine_scheme<2>(*eo), eo->json);
  });

  register_bench_thermostat(*bench);
  register_bench_dsmc(*bench);
  register_bench_dt_study(*bench);
  register_bench_dsmc_study(*bench);
}

}  // namespace haff::app
