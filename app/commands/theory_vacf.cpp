// `haff theory vacf`: velocity autocorrelation C(tau_w, tau) in the collision clock and real time.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_vacf(CLI::App& theory) {
  auto* cmd = theory.add_subcommand("vacf", "Velocity autocorrelation C(tau_w, tau): decay rate and curves");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto T0 = std::make_shared<double>(1.0);
  auto model_name = std::make_shared<std::string>("hard-sphere");
  auto closure_name = std::make_shared<std::string>("standard");
  auto tau_w = std::make_shared<std::string>("0");
  auto tau = std::make_shared<std::string>("0:300:10");
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1] (required without --config)");
  auto* T0_option =
      cmd->add_option("--T0", *T0, "Initial temperature of the temperature history")->capture_default_str();
  cmd->add_option("--model", *model_name, "hard-sphere, or maxwell (inelastic Maxwell model, Ben-Naim & Krapivsky)")
      ->capture_default_str();
  cmd->add_option("--closure", *closure_name,
                  "First-Sonine closure of the hard-sphere rate: standard (Maxwellian weight), modified (HCS weight, "
                  "exact initial slope), none")
      ->capture_default_str();
  cmd->add_option("--tau-w", *tau_w, "Waiting times: list or start:stop:step")->capture_default_str();
  cmd->add_option("--tau", *tau, "Collision times tau >= tau_w: list or start:stop:step")->capture_default_str();
  cmd->callback([o, r, T0, model_name, closure_name, tau_w, tau, r_option, T0_option] {
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    *T0 = given_or_run(T0_option, *T0, run_T0(*o), *T0, "--T0");
    const nlohmann::json j =
        haff::theory::queries::vacf(*o, *r, *T0, *model_name, *closure_name, parse_number_list(*tau_w, "--tau-w"),
                                    parse_number_list(*tau, "--tau"));
    std::string t = fmt::format("velocity autocorrelation  model = {}, closure = {}, d = {}, r = {}, a2 = {:.6g}\n",
                                *model_name, *closure_name, o->d, *r, j.at("a2").get<double>());
    t += fmt::format("  decay rate per collision gamma = {:.10g}   (Maxwellian level {:.10g})\n",
                     j.at("gamma").get<double>(), j.at("gamma_maxwellian").get<double>());
    for (const auto& c : j.at("curves")) {
      t += fmt::format("  tau_w = {} (t_w = {:.8g}, T_w = {:.8g})\n", c.at("tau_w").get<double>(),
                       c.at("t_w").get<double>(), c.at("T_w").get<double>());
      t += fmt::format("    {:>10} {:>10} {:>14} {:>14} {:>14}\n", "tau", "lag", "t", "C", "C/C(tau_w)");
      for (std::size_t i = 0; i < c.at("tau").size(); ++i)
        t += fmt::format("    {:>10.6g} {:>10.6g} {:>14.8g} {:>14.8g} {:>14.8g}\n", c["tau"][i].get<double>(),
                         c["lag"][i].get<double>(), c["t"][i].get<double>(), c["C"][i].get<double>(),
                         c["C_normalised"][i].get<double>());
    }
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
