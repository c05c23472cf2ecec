#include <cmath>
#include <stdexcept>

#include "theory/haff_law.hpp"
#include "theory/queries/queries.hpp"
#include "theory/temperature_ode.hpp"

namespace haff::theory::queries {

nlohmann::json ode(const GasInputs& in, double r, double T0, const TimeGrid& grid, const std::string& a2_evolution,
                   double a2_initial) {
  const auto gas = in.gas();
  const TemperatureModel model = make_temperature_model(gas, r, in.heating(), in.approximation());
  TemperatureOdeOptions opts;
  if (a2_evolution == "relaxing")
    opts.a2_evolution = A2Evolution::relaxing;
  else if (a2_evolution != "constant")
    throw std::invalid_argument("--a2-evolution " + a2_evolution + " is not one of constant, relaxing");
  opts.a2_initial = a2_initial;
  const TemperatureHistory h = grid.tau.empty() && !grid.t.empty()
                                   ? integrate_temperature_at_time(model, T0, grid.t, opts)
                                   : integrate_temperature_at_tau(model, T0, grid.tau, opts);
  nlohmann::json j = {{"tau", h.tau},
                      {"T", h.T},
                      {"t", h.t},
                      {"a2", h.a2},
                      {"r", r},
                      {"T0", T0},
                      {"heating_rate", model.heating},
                      {"eps_tau", model.eps_tau()},
                      {"a2_evolution", a2_evolution},
                      {"inputs", in.inputs()}};
  // The exact closed form in tau (constant a2), for comparison.
  if (opts.a2_evolution == A2Evolution::constant && (model.heating == 0.0 || r < 1.0)) {
    std::vector<double> exact;
    for (double tau : h.tau) exact.push_back(closed_form_temperature_at_tau(model, T0, tau));
    j["T_closed_form"] = exact;
  }
  if (model.heating > 0.0 && r < 1.0) j["Ts"] = heated_steady_temperature(model);
  return j;
}

nlohmann::json haff(const GasInputs& in, double r, double T0, const TimeGrid& grid) {
  const auto gas = in.gas();
  const TemperatureModel model = make_temperature_model(gas, r, WhiteNoiseHeating{}, in.approximation());
  std::vector<double> tau, t, T;
  if (grid.tau.empty() && !grid.t.empty()) {
    t = grid.t;
    for (double x : t) {
      tau.push_back(haff_tau_at_time(model, T0, x));
      T.push_back(haff_temperature_at_time(model, T0, x));
    }
  } else {
    tau = grid.tau;
    for (double x : tau) {
      t.push_back(haff_time_at_tau(model, T0, x));
      T.push_back(haff_temperature_at_tau(model, T0, x));
    }
  }
  const double t0 = haff_time_scale(model, T0);
  return {{"tau", tau},
          {"t", t},
          {"T", T},
          {"t0", std::isinf(t0) ? nlohmann::json(nullptr) : nlohmann::json(t0)},
          {"eps_tau", model.eps_tau()},
          {"a2", model.a2},
          {"r", r},
          {"T0", T0},
          {"inputs", in.inputs()}};
}

}  // namespace haff::theory::queries
