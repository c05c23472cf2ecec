// `haff theory structure`: the velocity and density structure factors of the heated gas from linear
// fluctuating hydrodynamics, its correlation lengths, and the shear mode of free cooling.
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "app/commands/theory_common.hpp"
#include "theory/structure.hpp"

namespace haff::app::theory_cli {

namespace {
nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
nlohmann::json finite_list(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(finite_or_null(x));
  return out;
}
}  // namespace

void register_structure(CLI::App& theory) {
  auto* cmd = theory.add_subcommand(
      "structure", "Structure factors S(k), S_par/T, S_perp/T of the heated gas and correlation lengths");
  auto o = std::make_shared<CommonOptions>();
  auto r = std::make_shared<double>(0.0);
  auto k_max = std::make_shared<double>(4.0 * 3.14159265358979323846);
  auto extra = std::make_shared<int>(16);
  auto n2 = std::make_shared<int>(9);
  auto tau = std::make_shared<std::string>("0,5,10,20,40,80");
  add_common_options(*cmd, *o, true);
  cmd->add_option("--r", *r, "Normal restitution coefficient in (0, 1]")->required();
  cmd->add_option("--n2-max", *n2, "Box wave vectors with |n|^2 up to this (the exact shells)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--extra", *extra, "Log-spaced wave numbers above them, up to --k-max")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--k-max", *k_max, "Largest wave number (1/sigma)")->check(CLI::PositiveNumber);
  cmd->add_option("--tau", *tau, "Free cooling: collisions per particle at which S_perp(k_min, tau)/T is given");
  cmd->callback([o, r, k_max, extra, n2, tau] {
    namespace th = haff::theory;
    const auto gas = o->gas();
    const auto approx = o->approximation();
    const double L = std::pow(static_cast<double>(o->N) / o->n, 1.0 / o->d);
    const auto k = th::box_wave_numbers(o->d, L, *n2, *extra, *k_max);
    const th::HeatedStructure s = th::heated_structure(gas, *r, o->heating(), k, approx);
    const auto& h = s.hydro;
    nlohmann::json j = {
        {"k", s.k},
        {"S", s.S},
        {"S_par", s.S_par},
        {"S_perp", s.S_perp},
        {"S_equilibrium", s.S_equilibrium},
        {"xi_perp", finite_or_null(s.xi_perp)},
        {"xi_par", finite_or_null(s.xi_par)},
        {"tail_par", s.tail_par},
        {"tail_perp", s.tail_perp},
        {"shear_rate_t", s.shear_rate_t},
        {"shear_rate_tau", s.shear_rate_tau},
        {"L", L},
        {"k_min", k.front()},
        {"T", h.T},
        {"a2", h.a2},
        {"zeta", h.zeta},
        {"omega", h.omega},
        {"nu", h.nu},
        {"nu_longitudinal", h.nu_longitudinal},
        {"thermal_diffusivity", h.thermal_diffusivity},
        {"Z", h.Z},
        {"S0", h.S0},
        {"r", *r},
        {"transport",
         "Enskog-level kinetic parts, first Sonine, white-noise steady state (Garzo & Montanero 2002); docs/theory.md"},
        {"inputs", o->inputs()},
    };
    std::string t =
        fmt::format("heated gas, linear fluctuating hydrodynamics  d = {}, n = {}, r = {}, N = {} (L = {:.6g})\n", o->d,
                    o->n, *r, o->N, L);
    t += fmt::format("  {:<44} {:.6g}\n", "transverse correlation length xi_perp", s.xi_perp);
    t += fmt::format("  {:<44} {:.6g}\n", "longitudinal correlation length xi_par", s.xi_par);
    t += fmt::format("  {:>10} {:>12} {:>12} {:>12} {:>14}\n", "k", "S", "S_par/T", "S_perp/T", "nu k^2/omega");
    for (std::size_t q = 0; q < k.size(); ++q)
      t += fmt::format("  {:>10.5g} {:>12.6g} {:>12.6g} {:>12.6g} {:>14.6g}\n", s.k[q], s.S[q], s.S_par[q], s.S_perp[q],
                       s.shear_rate_tau[q]);
    if (*r < 1.0) {
      const auto taus = parse_number_list(*tau, "--tau");
      const double k0 = k.front();
      const auto X = th::cooling_transverse_structure(gas, *r, k0, taus, approx);
      j["cooling"] = {{"k", k0},
                      {"tau", taus},
                      {"S_perp", finite_list(X)},
                      {"rate_per_collision", th::cooling_transverse_rate(gas, *r, k0, approx)}};
      t += fmt::format("  free cooling at k_min = {:.5g}: S_perp/T growth rate per collision {:+.6g}\n", k0,
                       th::cooling_transverse_rate(gas, *r, k0, approx));
    }
    emit(o->json, j, t);
  });
}

}  // namespace haff::app::theory_cli
