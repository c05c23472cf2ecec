// `haff bench dsmc`: end-to-end throughput of the homogeneous DSMC solver (md/dsmc/).
// Maxwellian velocities at T0 = 1, a short elastic relaxation (not timed), then free cooling for
// --tau collisions per particle, timed; prints collisions per CPU second of the timed part (CPU
// time: on a shared machine wall time also counts the time other jobs hold the core, so
// throughput is quoted per CPU second, as the engine's anchors are). --rule selects the collision
// rule of the timed part (constant r, rough spheres with --beta and --q, viscoelastic with --b), so
// that the cost per collision of each rule's kernel can be compared with constant r. The benchmark
// is a run configuration built and started by the run driver (app/commands/bench_run.hpp).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/bench_dsmc.hpp"
#include "app/commands/bench_run.hpp"
#include "app/commands/process_stats.hpp"

namespace haff::app {

namespace {

struct BenchDsmcOptions {
  int d = 3;
  long long N = 100000;
  double n = 0.02;
  double r = 0.9;
  std::string kernel = "hard-sphere";
  std::string rule = "constant";
  double beta = 0.4;  // rough spheres
  double q = 0.4;     // rough spheres
  double b = 0.1;     // viscoelastic spheres
  double tau = 20.0;
  double warmup_tau = 1.0;
  long long seed = 1;
  std::vector<std::string> sets;
  bool json = false;
};

// The benchmark as a run configuration of the DSMC solver; the Maxwell kernel collides at the
// hard-sphere Enskog rate of the initial temperature T0 = 1 (its default, md/config/validate.cpp).
md::config::RunConfig dsmc_bench_config(const BenchDsmcOptions& o) {
  const std::string toml = fmt::format(
      "[system]\nd = {}\nN = {}\nn = {}\nseed = {}\nsolver = \"dsmc\"\n[dsmc]\nkernel = \"{}\"\n"
      "[equilibration]\ntau = {}\n[production]\nrule = \"{}\"\ntau_max = {}\n[sampling]\ntau_w = "
      "[]\n[sampling.tau]\nspacing = \"none\"\n",
      o.d, o.N, md::config::format_real(o.n), o.seed, o.kernel, md::config::format_real(o.warmup_tau), o.rule,
      md::config::format_real(o.tau));
  auto overrides = rule_overrides(o.rule, {{"production.r", o.r},
                                           {"production.beta", o.beta},
                                           {"system.inertia_q", o.q},
                                           {"production.viscoelastic_b", o.b}});
  overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
  return bench_configuration(toml, overrides);
}

template <class Sim>
nlohmann::json run_bench(const md::config::RunConfig& c) {
  auto sim = md::run::SolverOps<Sim>::build(c, 0);
  equilibrate_and_start_production(*sim, c, [](Sim& s, double tau) { s.run(md::StopCondition::at_tau(tau)); });
  const auto candidates0 = sim->scheme_stats().candidates;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  sim->run(md::StopCondition::at_tau(*c.production.tau_max));
  const double cpu = process_cpu_seconds() - cpu_start;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto candidates = sim->scheme_stats().candidates - candidates0;
  const auto collisions = sim->counters().collisions;
  nlohmann::json j = {
      {"benchmark", "dsmc"},
      {"solver", "dsmc"},
      {"kernel", Sim::kernel_type::name},
      {"rule", Sim::rule_type::name},
      {"d", Sim::dimension},
      {"N", c.system.N},
      {"n", c.system.number_density()},
      {"chi", c.dsmc.chi ? nlohmann::json(*c.dsmc.chi) : nlohmann::json(nullptr)},
      {"seed", c.system.seed},
      {"collisions", collisions},
      {"candidates", candidates},
      {"acceptance", candidates > 0 ? static_cast<double>(collisions) / static_cast<double>(candidates) : 0.0},
      {"tau", sim->tau()},
      {"time", sim->time()},
      {"T", sim->view().temperature()},
      {"wall_s", wall},
      {"cpu_s", cpu},
      {"collisions_per_s", cpu > 0.0 ? static_cast<double>(collisions) / cpu : 0.0},
      {"collisions_per_wall_s", wall > 0.0 ? static_cast<double>(collisions) / wall : 0.0},
      {"ns_per_collision", collisions > 0 ? cpu * 1e9 / static_cast<double>(collisions) : 0.0},
      {"peak_rss_bytes", peak_rss_bytes()}};
  // The rule's parameters in production, by their keys' last names (r, beta, inertia_q, ...).
  using Rule = typename Sim::rule_type;
  const md::RuleParameters p = md::run::rule_parameters<Rule>(c, true);
  for (const md::ParameterKey& key : Rule::keys) j[std::string(key.path.substr(key.path.rfind('.') + 1))] = p[key];
  return j;
}

// The simulation type `haff run` would choose for the configuration (md/run/engine_types.hpp).
nlohmann::json bench_dsmc(const BenchDsmcOptions& o) {
  const md::config::RunConfig c = dsmc_bench_config(o);
  return md::run::dispatch_simulation(c, [&]<class Sim>() -> nlohmann::json {
    using Thermostat = typename Sim::thermostat_type;
    if constexpr (Thermostat::has_global_actions || Thermostat::has_particle_events ||
                  !requires { typename Sim::kernel_type; }) {
      throw std::invalid_argument("haff bench dsmc times free cooling of the DSMC solver");
    } else {
      return run_bench<Sim>(c);
    }
  });
}

}  // namespace

void register_bench_dsmc(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "dsmc", "Throughput of the DSMC solver: free cooling from a Maxwellian, collisions per second (timed part)");
  auto o = std::make_shared<BenchDsmcOptions>();
  cmd->add_option("--d", o->d, "Dimension, 2 or 3")->check(CLI::IsMember({2, 3}));
  cmd->add_option("--N", o->N, "Number of simulated particles")->check(CLI::Range(2LL, (1LL << 31) - 1));
  cmd->add_option("--n", o->n, "Number density (sets the Enskog chi and the rate)")->check(CLI::PositiveNumber);
  cmd->add_option("--r", o->r, "Normal restitution coefficient in (0, 1] (production.r)");
  cmd->add_option("--kernel", o->kernel, "Collision kernel (dsmc.kernel)")
      ->check(CLI::IsMember(md::config::enum_names<md::DsmcKernel>()));
  cmd->add_option("--rule", o->rule, "Collision rule of the timed part (production.rule)")
      ->check(CLI::IsMember(md::config::enum_names<md::config::CollisionRule>()));
  cmd->add_option("--beta", o->beta, "Tangential restitution of --rule rough (production.beta)");
  cmd->add_option("--q", o->q, "Moment of inertia factor of --rule rough (system.inertia_q)");
  cmd->add_option("--b", o->b, "Material constant of --rule viscoelastic (production.viscoelastic_b)");
  cmd->add_option("--tau", o->tau, "Timed collisions per particle")->check(CLI::PositiveNumber);
  cmd->add_option("--warmup-tau", o->warmup_tau, "Untimed elastic collisions per particle before timing")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "Seed of the random stream")->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", o->sets, "Set a configuration key of the benchmark's run (key=value)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] {
    const nlohmann::json j = bench_dsmc(*o);
    if (o->json) {
      std::cout << j.dump() << '\n';
      return;
    }
    std::cout << fmt::format(
        "dsmc {} {} d = {} N = {} r = {}: {} collisions in {:.3f} CPU s = {:.4g} collisions/s ({:.1f} ns per "
        "collision, "
        "acceptance {:.3f}); tau = {:.3f}, t = {:.6g}, T = {:.6g}\n",
        j["kernel"].get<std::string>(), j["rule"].get<std::string>(), o->d, o->N,
        j.contains("r") ? j["r"].dump() : std::string("(impact-speed law)"), j["collisions"].get<std::uint64_t>(),
        j["cpu_s"].get<double>(), j["collisions_per_s"].get<double>(), j["ns_per_collision"].get<double>(),
        j["acceptance"].get<double>(), j["tau"].get<double>(), j["time"].get<double>(), j["T"].get<double>());
  });
}

}  // namespace haff::app
