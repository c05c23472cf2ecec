// `haff theory ode` (the temperature ODE by CVODE) and `haff theory haff` (closed forms).
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"
#include "theory/temperature_model.hpp"

namespace haff::app::theory_cli {

namespace {
struct TimeGrid {
  std::string tau;
  std::string t;
};

// The sampling points the options name: --t when given, else --tau (default 0:1000:100).
haff::theory::queries::TimeGrid time_grid(const TimeGrid& g) {
  if (!g.t.empty()) return {{}, parse_number_list(g.t, "--t")};
  return {parse_number_list(g.tau.empty() ? "0:1000:100" : g.tau, "--tau"), {}};
}

void add_grid_options(CLI::App& cmd, TimeGrid& g) {
  auto* tau = cmd.add_option("--tau", g.tau, "Collision times: list or start:stop:step (e.g. 0:1000:100)");
  auto* t = cmd.add_option("--t", g.t, "Real times instead of --tau: list or start:stop:step");
  tau->excludes(t);
}
}  // namespace

void register_ode(CLI::App& theory) {
  auto* cmd = theory.add_subcommand("ode", "Granular temperature T and real time t along the collision clock (CVODE)");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto T0 = std::make_shared<double>(1.0);
  auto grid = std::make_shared<TimeGrid>();
  auto evolution = std::make_shared<std::string>("constant");
  auto a2_initial = std::make_shared<double>(0.0);
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1] (required without --config)");
  auto* T0_option = cmd->add_option("--T0", *T0, "Initial temperature")->capture_default_str();
  add_grid_options(*cmd, *grid);
  cmd->add_option(
         "--a2-evolution", *evolution,
         "constant (a2 of the state throughout) or relaxing (a2 follows its moment equation from --a2-initial)")
      ->capture_default_str();
  cmd->add_option("--a2-initial", *a2_initial, "Initial a2 when it relaxes (0: Maxwellian start)")
      ->capture_default_str();
  cmd->callback([o, r, T0, grid, evolution, a2_initial, r_option, T0_option] {
    namespace th = haff::theory;
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    *T0 = given_or_run(T0_option, *T0, run_T0(*o), *T0, "--T0");
    const nlohmann::json j = th::queries::ode(*o, *r, *T0, time_grid(*grid), *evolution, *a2_initial);
    // The a2 of the state (the header; with relaxing evolution the a2 column differs from it).
    const double model_a2 = th::make_temperature_model(o->gas(), *r, o->heating(), o->approximation()).a2;
    std::string t =
        fmt::format("temperature ODE (CVODE)  d = {}, n = {}, r = {}, A = {}, N = {}, T0 = {}, a2 = {:.6g} ({})\n",
                    o->d, o->n, *r, o->A, o->N, *T0, model_a2, *evolution);
    t += fmt::format("  {:>12} {:>16} {:>16} {:>12}\n", "tau", "t", "T", "a2");
    for (std::size_t i = 0; i < j.at("tau").size(); ++i)
      t += fmt::format("  {:>12.6g} {:>16.10g} {:>16.10g} {:>12.6g}\n", j["tau"][i].get<double>(),
                       j["t"][i].get<double>(), j["T"][i].get<double>(), j["a2"][i].get<double>());
    emit(o->json, j, t);
  });
}

void register_haff(CLI::App& theory) {
  auto* cmd = theory.add_subcommand("haff", "Haff's law of free cooling in t and in tau (closed forms)");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto T0 = std::make_shared<double>(1.0);
  auto grid = std::make_shared<TimeGrid>();
  add_common_options(*cmd, *o, false);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1] (required without --config)");
  auto* T0_option = cmd->add_option("--T0", *T0, "Initial temperature")->capture_default_str();
  add_grid_options(*cmd, *grid);
  cmd->callback([o, r, T0, grid, r_option, T0_option] {
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    *T0 = given_or_run(T0_option, *T0, run_T0(*o), *T0, "--T0");
    const nlohmann::json j = haff::theory::queries::haff(*o, *r, *T0, time_grid(*grid));
    const auto& t0 = j.at("t0");
    std::string s = fmt::format(
        "Haff's law  d = {}, n = {}, r = {}, T0 = {}, a2 (HCS) = {:.6g}, t0 = {:.8g}, eps_tau = {:.8g}\n", o->d, o->n,
        *r, *T0, j.at("a2").get<double>(), t0.is_null() ? INFINITY : t0.get<double>(), j.at("eps_tau").get<double>());
    s += fmt::format("  {:>12} {:>16} {:>16}\n", "tau", "t", "T");
    for (std::size_t i = 0; i < j.at("tau").size(); ++i)
      s += fmt::format("  {:>12.6g} {:>16.10g} {:>16.10g}\n", j["tau"][i].get<double>(), j["t"][i].get<double>(),
                       j["T"][i].get<double>());
    emit(o->json, j, s);
  });
}

}  // namespace haff::app::theory_cli
