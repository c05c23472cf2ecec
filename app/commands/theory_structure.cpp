// `haff theory structure`: the velocity and density structure factors of the heated gas from linear
// fluctuating hydrodynamics, its correlation lengths, and the shear mode of free cooling.
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"

namespace haff::app::theory_cli {

void register_structure(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "structure", "Structure factors S(k), S_par/T, S_perp/T of the heated gas and correlation lengths");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto waves = std::make_shared<haff::theory::queries::WaveNumbers>();
  auto tau = std::make_shared<std::string>("0,5,10,20,40,80");
  add_common_options(*cmd, *o, true);
  auto* r_option = cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1] (required without --config)");
  cmd->add_option("--n2-max", waves->n2_max, "Box wave vectors with |n|^2 up to this (the exact shells)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--extra", waves->extra, "Log-spaced wave numbers above them, up to --k-max")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--k-max", waves->k_max, "Largest wave number (1/sigma)")->check(CLI::PositiveNumber);
  cmd->add_option("--tau", *tau, "Free cooling: collisions per particle at which S_perp(k_min, tau)/T is given");
  cmd->callback([o, r, waves, tau, r_option] {
    *r = given_or_run(r_option, *r, run_r(*o), std::nullopt, "--r");
    const nlohmann::json j = haff::theory::queries::structure(*o, *r, *waves, parse_number_list(*tau, "--tau"));
    auto x = [&j](const char* key) { return j.at(key).is_null() ? INFINITY : j.at(key).get<double>(); };
    std::string t =
        fmt::format("heated gas, linear fluctuating hydrodynamics  d = {}, n = {}, r = {}, N = {} (L = {:.6g})\n", o->d,
                    o->n, *r, o->N, x("L"));
    t += fmt::format("  {:<44} {:.6g}\n", "transverse correlation length xi_perp", x("xi_perp"));
    t += fmt::format("  {:<44} {:.6g}\n", "longitudinal correlation length xi_par", x("xi_par"));
    t += fmt::format("  {:>10} {:>12} {:>12} {:>12} {:>14}\n", "k", "S", "S_par/T", "S_perp/T", "nu k^2/omega");
    for (std::size_t q = 0; q < j.at("k").size(); ++q)
      t += fmt::format("  {:>10.5g} {:>12.6g} {:>12.6g} {:>12.6g} {:>14.6g}\n", j["k"][q].get<double>(),
                       j["S"][q].get<double>(), j["S_par"][q].get<double>(), j["S_perp"][q].get<double>(),
                       j["shear_rate_tau"][q].get<double>());
    if (j.contains("cooling"))
      t += fmt::format("  free cooling at k_min = {:.5g}: S_perp/T growth rate per collision {:+.6g}\n",
                       j["cooling"]["k"].get<double>(), j["cooling"]["rate_per_collision"].get<double>());
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
