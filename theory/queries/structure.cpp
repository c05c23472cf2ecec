#include <cmath>

#include "theory/queries/queries.hpp"
#include "theory/structure.hpp"

namespace haff::theory::queries {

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

nlohmann::json structure(const GasInputs& in, double r, const WaveNumbers& waves, const std::vector<double>& tau) {
  const auto gas = in.gas();
  const auto approx = in.approximation();
  const double L = std::pow(static_cast<double>(in.N) / in.n, 1.0 / in.d);
  const auto k = box_wave_numbers(in.d, L, waves.n2_max, waves.extra, waves.k_max);
  const HeatedStructure s = heated_structure(gas, r, in.heating(), k, approx);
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
      {"r", r},
      {"transport",
       "Enskog-level kinetic parts, first Sonine, white-noise steady state (Garzo & Montanero 2002); docs/theory.md"},
      {"inputs", in.inputs()},
  };
  if (r < 1.0) {
    const double k0 = k.front();
    j["cooling"] = {{"k", k0},
                    {"tau", tau},
                    {"S_perp", finite_list(cooling_transverse_structure(gas, r, k0, tau, approx))},
                    {"rate_per_collision", cooling_transverse_rate(gas, r, k0, approx)}};
  }
  return j;
}

}  // namespace haff::theory::queries
