#include <cmath>

#include "theory/queries/queries.hpp"
#include "theory/stability.hpp"
#include "theory/steady_state.hpp"
#include "theory/vacf.hpp"

namespace haff::theory::queries {

nlohmann::json table(const GasInputs& in, const std::vector<double>& r, std::optional<double> L) {
  const auto gas = in.gas();
  const auto approx = in.approximation();
  const double box = L && *L > 0.0 ? *L : std::pow(static_cast<double>(in.N) / in.n, 1.0 / in.d);
  nlohmann::json rows = nlohmann::json::array();
  for (double x : r) {
    const SteadyState s = steady_state(gas, x, in.heating(), approx);
    const double a2_hcs = a2_coefficient(in.d, x, SonineState::homogeneous_cooling, approx);
    const double gamma = vacf_decay_rate(VacfModel::hard_spheres, in.d, x, s.a2, VacfSonineClosure::standard, approx);
    const double gamma_hcs =
        vacf_decay_rate(VacfModel::hard_spheres, in.d, x, a2_hcs, VacfSonineClosure::standard, approx);
    const HcsStability st = hcs_stability(gas, x, approx);
    const BoxStability b = box_stability(gas, x, box, approx);
    rows.push_back({{"r", x},
                    {"Ts", s.Ts},
                    {"Ts_maxwellian", s.Ts_maxwellian},
                    {"a2_white_noise", s.a2},
                    {"a2_hcs", a2_hcs},
                    {"gamma", gamma},
                    {"gamma_hcs", gamma_hcs},
                    {"gamma_maxwell_model", vacf_decay_rate(VacfModel::maxwell_molecules, in.d, x)},
                    {"L_c_shear", st.L_c_shear},
                    {"L_c_heat", st.L_c_heat},
                    {"box_unstable", b.unstable()},
                    {"relaxation_rate_tau", s.relaxation_rate_tau},
                    {"omega_Ts", s.omega_Ts}});
  }
  return {{"L", box}, {"rows", rows}, {"inputs", in.inputs()}};
}

}  // namespace haff::theory::queries
