// `haff theory stability`: critical lengths of the homogeneous cooling state and a box's fate.
#include <cmath>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_stability(CLI::App& theory) {
  auto* cmd =
      theory.add_subcommand("stability", "Linear stability of the cooling state: critical lengths, growth rates");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto L = std::make_shared<double>(0.0);
  add_common_options(*cmd, *o, false);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1) (required without --config)");
  auto* L_option =
      cmd->add_option("--L", *L, "Edge of a periodic box (in sigma): is it stable? (--config: the run's longest edge)");
  cmd->callback([o, r, L, r_option, L_option] {
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    *L = given_or_run(L_option, *L, run_box_edge(*o), *L, "--L");
    const nlohmann::json j = haff::theory::queries::stability(*o, *r, *L);
    auto number = [](const nlohmann::json& x) { return x.is_null() ? INFINITY : x.get<double>(); };
    std::string t =
        fmt::format("stability of the homogeneous cooling state  d = {}, n = {}, r = {}, a2 (HCS) = {:.6g}\n", o->d,
                    o->n, *r, number(j.at("a2")));
    t += fmt::format("  {:<40} {:.8g}\n", "critical length, shear (vortices) L_c", number(j.at("L_c_shear")));
    t += fmt::format("  {:<40} {:.8g}\n", "critical length, heat (clusters)", number(j.at("L_c_heat")));
    t += fmt::format("  {:<40} {:.8g} / {:.8g}\n", "critical wave numbers k_c (shear / heat)",
                     number(j.at("k_c_shear")), number(j.at("k_c_heat")));
    t += fmt::format("  {:<40} zeta* = {:.6g}, eta* = {:.6g}, kappa* = {:.6g}, mu* = {:.6g}\n",
                     "dilute transport (BDKS)", number(j.at("zeta_star")), number(j.at("eta_star")),
                     number(j.at("kappa_star")), number(j.at("mu_star")));
    if (j.contains("box")) {
      const auto& b = j["box"];
      const bool shear = b.at("shear_unstable").get<bool>(), heat = b.at("heat_unstable").get<bool>();
      t += fmt::format("  box L = {}: smallest k = {:.6g}\n", number(b.at("L")), number(b.at("k_min")));
      t += fmt::format("    shear mode growth rate per collision        {:+.6g}  -> {}\n",
                       number(b.at("shear_growth_rate_per_collision")),
                       shear ? "UNSTABLE (L > L_c, vortices grow)" : "stable");
      t += fmt::format("    longitudinal mode growth rate per collision {:+.6g}  -> {}\n",
                       number(b.at("longitudinal_growth_rate_per_collision")),
                       heat ? "UNSTABLE (clusters grow)" : "stable");
      t += fmt::format("    the box is {}\n", b.at("unstable").get<bool>()
                                                  ? "UNSTABLE: free cooling leaves the homogeneous state"
                                                  : "stable: the homogeneous cooling state persists");
    }
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
