// `haff theory shear`: the steady uniform shear flow (theory/shear.hpp): reduced shear rate a*,
// pressure tensor P*_ij = P_ij/(nT), viscosity eta* and cooling rate zeta* at Grad's level (linear
// or with the quadratic collisional moment) or the BGK model's; with --a the steady temperature,
// with --a and --T the Navier-Stokes viscous heating (the elastic-limit check at r = 1).
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_shear(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "shear", "Steady uniform shear flow: a*, P*_ij, eta*, zeta* (Grad, Grad with quadratic terms, BGK model)");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto opt = std::make_shared<haff::theory::queries::ShearOptions>();
  auto a = std::make_shared<double>(0.0);
  auto T = std::make_shared<double>(0.0);
  cmd->add_option("--d", o->d, "Dimension (2 or 3)")->capture_default_str();
  cmd->add_option("--n", o->n, "Number density N/V in sigma^-d (sets phi, chi and the units of T)")
      ->capture_default_str();
  cmd->add_option("--sigma", o->sigma, "Particle diameter")->capture_default_str();
  cmd->add_option("--mass", o->mass, "Particle mass")->capture_default_str();
  cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1]")->required();
  cmd->add_option("--model", opt->model, "Level: grad, grad-nonlinear (quadratic collisional moment), bgk")
      ->capture_default_str();
  cmd->add_option("--density-model", opt->density_model,
                  "enskog (chi and the pair displacement, as EDMD), chi (rate factor only, as DSMC), boltzmann "
                  "(dilute limit)")
      ->capture_default_str();
  auto* a_opt = cmd->add_option("--a", *a, "Shear rate a: adds the steady temperature T and its rates (\"steady\")");
  auto* T_opt = cmd->add_option(
      "--T", *T, "Temperature: adds the Navier-Stokes viscous heating dT/dt at shear rate --a (\"viscous_heating\")");
  T_opt->needs(a_opt);
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, r, opt, a, a_opt, T, T_opt] {
    if (*a_opt) opt->a = *a;
    if (*T_opt) opt->T = *T;
    const nlohmann::json j = haff::theory::queries::shear(*o, *r, *opt);
    auto num = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("-") : fmt::format("{:.10g}", v.get<double>());
    };
    std::string t;
    t += fmt::format("uniform shear flow  d = {}, n = {}, r = {}, model {}, density model {}\n", o->d, o->n, *r,
                     opt->model, opt->density_model);
    t += fmt::format("  {:<40} {}\n", "reduced shear rate a* = a/nu_0(T)", num(j["a_star"]));
    t += fmt::format("  {:<40} {}\n", "P*_xx", num(j["P_xx"]));
    t += fmt::format("  {:<40} {}\n", "P*_yy", num(j["P_yy"]));
    t += fmt::format("  {:<40} {}\n", "P*_zz", num(j["P_zz"]));
    t += fmt::format("  {:<40} {}\n", "P*_xy", num(j["P_xy"]));
    t += fmt::format("  {:<40} {}\n", "eta* = -P_xy/(a eta_0)", num(j["eta_star"]));
    t += fmt::format("  {:<40} {}\n", "zeta* = zeta/nu_0", num(j["zeta_star"]));
    t += fmt::format("  {:<40} {}\n", "a2 (fourth cumulant)", num(j["a2"]));
    t += fmt::format("  {:<40} {}\n", "a* P*_xy + (d/2) zeta* (exactly 0)", num(j["energy_balance_residual"]));
    t += fmt::format("  {:<40} {} ({} with the second Sonine factor)\n", "Navier-Stokes eta/eta_0",
                     num(j["eta_navier_stokes"]), num(j["eta_navier_stokes_second_sonine"]));
    t += fmt::format("  {:<40} {}, chi = {}\n", "packing fraction", num(j["packing_fraction"]), num(j["chi"]));
    if (!j["steady"].is_null()) {
      const auto& s = j["steady"];
      t += fmt::format("  steady state at a = {}: T = {}, nu_0 = {}, eta_0 = {}, P_xy = {}, zeta = {}\n", num(s["a"]),
                       num(s["T"]), num(s["nu_0"]), num(s["eta_0"]), num(s["P_xy"]), num(s["zeta"]));
    } else if (*a_opt) {
      t += "  no steady state at r = 1: the elastic gas heats for ever\n";
    }
    if (!j["viscous_heating"].is_null()) {
      const auto& h = j["viscous_heating"];
      t += fmt::format("  viscous heating at T = {} (a* = {}): dT/dt = {} (second Sonine {}), heating {}, cooling {}\n",
                       num(h["T"]), num(h["a_star"]), num(h["dT_dt"]), num(h["dT_dt_second_sonine"]), num(h["heating"]),
                       num(h["cooling"]));
    }
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
