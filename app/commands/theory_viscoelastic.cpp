// `haff theory viscoelastic`: T(t) and a2(t) of a gas of viscoelastic spheres (theory/viscoelastic.hpp,
// CVODE), the late cooling exponent, and the heated steady state when A > 0.
#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

namespace {
struct TimeOptions {
  std::string t;  // explicit times; otherwise the log grid below
  double t_min = 0.1;
  double t_max = 1e8;
  int per_decade = 4;
};
}  // namespace

void register_viscoelastic(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "viscoelastic", "Viscoelastic spheres: T(t) and a2(t) (Brilliantov-Poeschel moment equations, CVODE)");
  auto o = std::make_shared<CommonOptions>();
  o->A = 0.0;  // free cooling unless asked
  auto v = std::make_shared<haff::theory::queries::ViscoelasticInputs>();
  auto g = std::make_shared<TimeOptions>();
  add_common_options(*cmd, *o, true);
  auto* b_option = cmd->add_option(
      "--b", v->b,
      "Material constant b = A kappa^(2/5) (velocity^(-1/5)): r = R(b v_n^(1/5)) (required without --config)");
  auto* T0_option = cmd->add_option("--T0", v->T0, "Initial temperature")->capture_default_str();
  cmd->add_option("--a2-initial", v->a2_initial, "Initial a2 (0: Maxwellian start)")->capture_default_str();
  auto* t = cmd->add_option("--t", g->t, "Times to report: list or start:stop:step (instead of the log grid)");
  cmd->add_option("--t-min", g->t_min, "First time > 0 of the log grid")->capture_default_str()->excludes(t);
  cmd->add_option("--t-max", g->t_max, "Last time of the log grid")->capture_default_str()->excludes(t);
  cmd->add_option("--per-decade", g->per_decade, "Log-grid points per decade")->capture_default_str()->excludes(t);
  cmd->add_option("--law", v->law, "Restitution in the collision integrals: exact (contact ODE) or series")
      ->capture_default_str();
  cmd->callback([o, v, g, b_option, T0_option] {
    namespace q = haff::theory::queries;
    v->b = given_or_run(b_option, v->b, o->run ? o->run->b : std::nullopt, std::nullopt, "--b");
    v->T0 = given_or_run(T0_option, v->T0, run_T0(*o), v->T0, "--T0");
    const auto times = g->t.empty() ? q::log_times(g->t_min, g->t_max, g->per_decade) : parse_number_list(g->t, "--t");
    const nlohmann::json j = q::viscoelastic(*o, *v, times);
    std::string s =
        fmt::format("viscoelastic spheres (CVODE)  d = {}, n = {}, b = {}, delta0 = {:.6g}, H = {}, T0 = {}\n", o->d,
                    o->n, v->b, j.at("delta0").get<double>(), j.at("heating_rate").get<double>(), v->T0);
    s += fmt::format("  {:>14} {:>16} {:>13} {:>14}\n", "t", "T", "a2", "tau");
    for (std::size_t i = 0; i < j.at("t").size(); ++i)
      s += fmt::format("  {:>14.6g} {:>16.10g} {:>13.6g} {:>14.6g}\n", j["t"][i].get<double>(), j["T"][i].get<double>(),
                       j["a2"][i].get<double>(), j["tau"][i].get<double>());
    if (!j["late_exponent"].is_null())
      s += fmt::format("  late exponent d ln T/d ln t = {:.5f} (asymptotically -5/3; Haff: -2)\n",
                       j["late_exponent"].get<double>());
    if (j.contains("steady"))
      s += fmt::format("  steady state: T = {:.10g}, a2 = {:.6g}\n", j["steady"]["T"].get<double>(),
                       j["steady"]["a2"].get<double>());
    emit(o->json, j, s);
  });
}

}  // namespace haff::app::theory_cli
