#include <cmath>

#include "theory/queries/queries.hpp"
#include "theory/shear.hpp"
#include "theory/transport.hpp"

namespace haff::theory::queries {

namespace {
// JSON has no NaN: an undefined value (P_zz in 2D, T without a steady state) is null.
nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json shear(const GasInputs& in, double r, const ShearOptions& options) {
  const ShearModel model = parse_shear_model(options.model, "--model");
  const ShearDensityModel density = parse_shear_density_model(options.density_model, "--density-model");
  const auto gas = in.gas();
  if (options.a) require_positive("shear rate --a", *options.a);
  if (options.T) {
    require_positive("temperature --T", *options.T);
    if (!options.a) throw std::invalid_argument("--T needs a shear rate --a (the viscous heating at T)");
  }
  const ShearState s = uniform_shear_state(gas, r, model, density);
  const int d = gas.d;
  nlohmann::json kinetic = {{"P_xx", s.Pk_xx}, {"P_yy", s.Pk_yy}, {"P_zz", number_or_null(s.Pk_zz)}, {"P_xy", s.Pk_xy}};
  const double trace = s.P_xx + s.P_yy + (d == 3 ? s.P_zz : 0.0);
  nlohmann::json j = {
      {"a_star", s.a_star},
      {"P_xx", s.P_xx},
      {"P_yy", s.P_yy},
      {"P_zz", number_or_null(s.P_zz)},
      {"P_xy", s.P_xy},
      {"eta_star", s.eta_star},
      {"zeta_star", s.zeta_star},
      {"kinetic", kinetic},
      {"pressure", trace / d},
      {"N1", s.P_xx - s.P_yy},
      {"N2", number_or_null(s.P_yy - s.P_zz)},
      {"energy_balance_residual", s.a_star * s.P_xy + 0.5 * d * s.zeta_star},
      {"a2", s.a2},
      {"beta", s.integrals.beta},
      {"eta_navier_stokes", shear_viscosity_navier_stokes(d, r, s.phi, false, density)},
      {"eta_navier_stokes_second_sonine", shear_viscosity_navier_stokes(d, r, s.phi, true, density)},
      {"packing_fraction", s.phi},
      {"chi", s.chi},
      {"iterations", s.iterations},
      {"model", shear_model_name(model)},
      {"density_model", shear_density_model_name(density)},
      {"r", r},
  };
  j["steady"] = nullptr;
  j["viscous_heating"] = nullptr;
  if (options.a) {
    const double a = *options.a;
    const auto T = steady_shear_temperature(gas, s, a);
    if (T) {
      const double nu0 = reference_collision_frequency(gas, *T);
      const double eta0 = elastic_shear_viscosity(gas, *T);
      j["steady"] = {{"a", a},
                     {"T", *T},
                     {"nu_0", nu0},
                     {"eta_0", eta0},
                     {"P_xy", s.P_xy * gas.n * *T},
                     {"zeta", s.zeta_star * nu0},
                     {"collision_frequency", s.chi * (d + 2.0) / 4.0 * nu0}};
    }
    if (options.T) {
      const ViscousHeating h = viscous_heating(gas, r, a, *options.T, density);
      j["viscous_heating"] = {{"a", a},
                              {"T", *options.T},
                              {"a_star", a / reference_collision_frequency(gas, *options.T)},
                              {"eta", h.eta},
                              {"eta_second_sonine", h.eta_second_sonine},
                              {"heating", h.heating},
                              {"heating_second_sonine", h.heating_second_sonine},
                              {"cooling", h.cooling},
                              {"dT_dt", h.dT_dt},
                              {"dT_dt_second_sonine", h.dT_dt_second_sonine}};
    }
  }
  nlohmann::json inputs = {{"d", gas.d},
                           {"n", gas.n},
                           {"sigma", gas.sigma},
                           {"mass", gas.mass},
                           {"model", options.model},
                           {"density_model", options.density_model}};
  inputs["a"] = options.a ? nlohmann::json(*options.a) : nlohmann::json(nullptr);
  inputs["T"] = options.T ? nlohmann::json(*options.T) : nlohmann::json(nullptr);
  j["inputs"] = inputs;
  return j;
}

}  // namespace haff::theory::queries
