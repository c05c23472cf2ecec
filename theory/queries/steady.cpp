#include "theory/queries/queries.hpp"
#include "theory/steady_state.hpp"

namespace haff::theory::queries {

nlohmann::json steady(const GasInputs& in, double r) {
  const auto gas = in.gas();
  const SteadyState s = steady_state(gas, r, in.heating(), in.approximation());
  return {
      {"Ts", s.Ts},
      {"Ts_maxwellian", s.Ts_maxwellian},
      {"a2", s.a2},
      {"relaxation_rate_tau", s.relaxation_rate_tau},
      {"relaxation_rate_t", s.relaxation_rate_t},
      {"omega_Ts", s.omega_Ts},
      {"omega_Ts_maxwellian", s.omega_Ts_maxwellian},
      {"mean_free_time", s.mean_free_time},
      {"mean_free_path", s.mean_free_path},
      {"heating_rate", s.heating_rate},
      {"eps_tau", s.eps_tau},
      {"packing_fraction", packing_fraction(gas)},
      {"chi", contact_value(gas)},
      {"r", r},
      {"inputs", in.inputs()},
  };
}

}  // namespace haff::theory::queries
