// `haff theory steady`: the heated steady state (Ts, a2, relaxation rate, collision statistics).
#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_steady(CLI::App& theory) {
  auto* cmd = theory.add_subcommand("steady", "Steady state of the white-noise-heated gas: Ts, a2, relaxation rate");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1) (required without --config)");
  cmd->callback([o, r, r_option] {
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    const nlohmann::json j = haff::theory::queries::steady(*o, *r);
    auto row = [&j](const char* label, const char* key) {
      return fmt::format("  {:<34} {:.10g}\n", label, j.at(key).get<double>());
    };
    std::string t;
    t += fmt::format("heated steady state  d = {}, n = {}, r = {}, A = {}, N = {}, Sonine: {}\n", o->d, o->n, *r, o->A,
                     o->N, o->sonine);
    t += row("Ts (with a2)", "Ts");
    t += row("Ts (Maxwellian, a2 = 0)", "Ts_maxwellian");
    t += row("a2 (white-noise thermostat)", "a2");
    t += row("heating rate H", "heating_rate");
    t += row("eps_tau", "eps_tau");
    t += row("relaxation rate per collision", "relaxation_rate_tau");
    t += row("relaxation rate per unit time", "relaxation_rate_t");
    t += row("collision frequency omega(Ts)", "omega_Ts");
    t += row("mean free time", "mean_free_time");
    t += row("mean free path", "mean_free_path");
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
