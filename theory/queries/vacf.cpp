#include <stdexcept>

#include "theory/queries/queries.hpp"
#include "theory/temperature_model.hpp"
#include "theory/vacf.hpp"

namespace haff::theory::queries {

namespace {

VacfModel model_named(const std::string& name) {
  if (name == "hard-sphere" || name == "hard-spheres") return VacfModel::hard_spheres;
  if (name == "maxwell") return VacfModel::maxwell_molecules;
  throw std::invalid_argument("--model " + name + " is not one of hard-sphere, maxwell");
}

VacfSonineClosure closure_named(const std::string& name) {
  if (name == "standard") return VacfSonineClosure::standard;
  if (name == "modified") return VacfSonineClosure::modified;
  if (name == "none") return VacfSonineClosure::none;
  throw std::invalid_argument("--closure " + name + " is not one of standard, modified, none");
}

}  // namespace

nlohmann::json vacf(const GasInputs& in, double r, double T0, const std::string& model_name,
                    const std::string& closure_name, const std::vector<double>& tau_w, const std::vector<double>& tau) {
  const VacfModel model = model_named(model_name);
  const VacfSonineClosure closure = closure_named(closure_name);
  const auto gas = in.gas();
  const auto approx = in.approximation();
  // The hard-sphere temperature history (CVODE) gives T(tau_w) and t(tau) for either rate.
  const TemperatureModel tm = make_temperature_model(gas, r, in.heating(), approx);
  const double gamma = vacf_decay_rate(model, in.d, r, tm.a2, closure, approx);
  const auto curves = vacf_curves(tm, T0, gamma, tau_w, tau, gas.mass);

  nlohmann::json jc = nlohmann::json::array();
  for (const auto& c : curves)
    jc.push_back({{"tau_w", c.tau_w},
                  {"t_w", c.t_w},
                  {"T_w", c.T_w},
                  {"tau", c.tau},
                  {"lag", c.lag},
                  {"t", c.t},
                  {"C", c.C},
                  {"C_normalised", c.C_normalised}});
  nlohmann::json j = {
      {"gamma", gamma},
      {"gamma_maxwellian", vacf_decay_rate(model, in.d, r, 0.0, VacfSonineClosure::none, approx)},
      {"gamma_standard", vacf_decay_rate(model, in.d, r, tm.a2, VacfSonineClosure::standard, approx)},
      {"gamma_initial_slope", vacf_decay_rate(model, in.d, r, tm.a2, VacfSonineClosure::modified, approx)},
      {"a2", tm.a2},
      {"model", model_name},
      {"closure", closure_name},
      {"temperature_history",
       tm.heating > 0.0 ? "heated hard-sphere ODE (CVODE)" : "free cooling, hard-sphere ODE (CVODE)"},
      {"r", r},
      {"T0", T0},
      {"curves", jc},
      {"inputs", in.inputs()},
  };
  if (tm.heating == 0.0 && r < 1.0)
    j["free_cooling_identity_exponent"] = free_cooling_identity_exponent(model, in.d, r, tm.a2, closure, approx);
  return j;
}

}  // namespace haff::theory::queries
