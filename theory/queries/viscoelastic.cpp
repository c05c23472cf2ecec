#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "theory/heating.hpp"
#include "theory/queries/queries.hpp"
#include "theory/viscoelastic.hpp"

namespace haff::theory::queries {

std::vector<double> log_times(double t_min, double t_max, int per_decade) {
  if (!(t_min > 0.0) || !(t_max > t_min))
    throw std::invalid_argument(fmt::format("--t-min {} and --t-max {} must satisfy 0 < t-min < t-max", t_min, t_max));
  if (per_decade < 1) throw std::invalid_argument(fmt::format("--per-decade {} must be at least 1", per_decade));
  std::vector<double> t{0.0};
  const int n = static_cast<int>(std::ceil(std::log10(t_max / t_min) * per_decade - 1e-9));
  for (int k = 0; k <= n; ++k)
    t.push_back(std::min(t_max, t_min * std::pow(10.0, static_cast<double>(k) / per_decade)));
  return t;
}

nlohmann::json viscoelastic(const GasInputs& in, const ViscoelasticInputs& v, const std::vector<double>& times) {
  ViscoelasticModel model;
  model.gas = in.gas();
  model.b = v.b;
  model.heating = heating_rate(in.heating(), in.mass);
  if (v.law == "series")
    model.law = ViscoelasticLaw::series;
  else if (v.law != "exact")
    throw std::invalid_argument(fmt::format("--law {} is not one of exact, series", v.law));
  validate(model);
  if (in.sonine != "linear")
    throw std::invalid_argument(
        fmt::format("--sonine {}: the viscoelastic moment equations are linear in a2 (--sonine linear)", in.sonine));
  const auto h = integrate_viscoelastic(model, v.T0, v.a2_initial, times);
  nlohmann::json j = {{"t", h.t},
                      {"T", h.T},
                      {"a2", h.a2},
                      {"tau", h.tau},
                      {"asymptotic_exponent", -5.0 / 3.0},
                      {"haff_exponent", -2.0},
                      {"b", v.b},
                      {"delta0", viscoelastic_delta(model, v.T0)},
                      {"T0", v.T0},
                      {"a2_initial", v.a2_initial},
                      {"law", v.law},
                      {"heating_rate", model.heating},
                      {"inputs", in.inputs()}};
  const bool cooling = model.heating == 0.0 && v.b > 0.0;
  j["late_exponent"] =
      h.t.size() >= 2 && h.t[h.t.size() - 2] > 0.0 ? nlohmann::json(late_cooling_exponent(h)) : nlohmann::json(nullptr);
  if (cooling) {
    std::vector<double> lead;
    for (double x : h.t) lead.push_back(viscoelastic_leading_temperature(model, v.T0, x));
    j["T_leading_order"] = lead;
    j["t0_leading_order"] = viscoelastic_leading_time_scale(model, v.T0);
  }
  if (model.heating > 0.0 && v.b > 0.0) {
    const auto s = viscoelastic_steady_state(model);
    j["steady"] = {{"T", s.T}, {"a2", s.a2}, {"delta", s.delta}};
  }
  return j;
}

}  // namespace haff::theory::queries
