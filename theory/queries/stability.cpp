#include <cmath>

#include "theory/queries/queries.hpp"
#include "theory/stability.hpp"

namespace haff::theory::queries {

namespace {
nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json stability(const GasInputs& in, double r, std::optional<double> L) {
  const auto gas = in.gas();
  const auto approx = in.approximation();
  const HcsStability s = hcs_stability(gas, r, approx);
  nlohmann::json j = {
      {"k_c_shear", s.k_shear},
      {"k_c_heat", s.k_heat},
      {"L_c_shear", s.L_c_shear},
      {"L_c_heat", finite_or_null(s.L_c_heat)},
      {"k_star_c_shear", s.k_star_shear},
      {"k_star_c_heat", s.k_star_heat},
      {"length_unit", s.length_unit},
      {"a2", s.transport.a2},
      {"zeta_star", s.transport.zeta_star},
      {"eta_star", s.transport.eta_star},
      {"kappa_star", s.transport.kappa_star},
      {"mu_star", s.transport.mu_star},
      {"transport", "dilute Boltzmann, first Sonine (Brey, Dufty, Kim & Santos 1998)"},
      {"r", r},
      {"inputs", in.inputs()},
  };
  if (L && *L > 0.0) {
    const BoxStability b = box_stability(gas, r, *L, approx);
    j["box"] = {{"L", b.L},
                {"k_min", b.k_min},
                {"shear_growth_rate_per_collision", b.shear_growth_rate_per_collision},
                {"longitudinal_growth_rate_per_collision", b.longitudinal_growth_rate_per_collision},
                {"shear_unstable", b.shear_unstable},
                {"heat_unstable", b.heat_unstable},
                {"unstable", b.unstable()}};
    j["unstable"] = b.unstable();
  }
  return j;
}

}  // namespace haff::theory::queries
