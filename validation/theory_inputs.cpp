#include "validation/theory_inputs.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/collision_frequency.hpp"

namespace haff::validation {

double TheoryInputs::min_edge() const {
  return box.empty() ? 0.0 : *std::min_element(box.begin(), box.end());
}

TheoryInputs theory_inputs(const md::config::RunConfig& c) {
  TheoryInputs in;
  in.gas = theory::Gas{c.system.d, c.system.number_density(), c.system.sigma, c.system.mass};
  in.r = c.production.r;
  in.N = c.system.N;
  in.T0 = c.initial.T0;
  in.box = c.system.box_edges();
  if (c.thermostat.kind != md::config::ThermostatKind::named("none")) {
    // Both noise distributions have variance 1/12 per component (docs/config.md, thermostat.noise).
    in.heating = theory::WhiteNoiseHeating{c.thermostat.A, theory::uniform_kick_variance, c.system.N};
    in.state = GasState::white_noise;
  } else {
    in.state = in.r < 1.0 ? GasState::cooling : GasState::elastic;
  }
  return in;
}

const char* to_string(GasState s) {
  switch (s) {
    case GasState::elastic:
      return "elastic";
    case GasState::cooling:
      return "cooling";
    case GasState::white_noise:
      return "white_noise";
  }
  return "unknown";
}

GasState parse_gas_state(const std::string& text) {
  if (text == "elastic") return GasState::elastic;
  if (text == "cooling") return GasState::cooling;
  if (text == "white_noise") return GasState::white_noise;
  throw std::invalid_argument(fmt::format("unknown state \"{}\": use elastic, cooling or white_noise", text));
}

double state_a2(const TheoryInputs& in, GasState state, theory::SonineApproximation approximation) {
  switch (state) {
    case GasState::elastic:
      return 0.0;
    case GasState::cooling:
      return theory::a2_coefficient(in.gas.d, in.r, theory::SonineState::homogeneous_cooling, approximation);
    case GasState::white_noise:
      return theory::a2_coefficient(in.gas.d, in.r, theory::SonineState::white_noise, approximation);
  }
  return 0.0;
}

theory::TemperatureModel temperature_model(const TheoryInputs& in, GasState state,
                                           theory::SonineApproximation approximation) {
  theory::TemperatureModel m;
  m.d = in.gas.d;
  m.r = in.r;
  m.omega_1 = theory::collision_frequency_unit_temperature(in.gas);
  m.a2 = state_a2(in, state, approximation);
  m.approximation = approximation;
  m.heating = in.heated() ? theory::heating_rate(in.heating, in.gas.mass) : 0.0;
  return m;
}

theory::TemperatureHistory temperature_history(const TheoryInputs& in, GasState state,
                                               theory::SonineApproximation approximation, std::vector<double> taus,
                                               bool relaxing, double a2_initial) {
  std::vector<double> sorted = taus;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const auto model = temperature_model(in, state, approximation);
  theory::TemperatureHistory h;
  if (in.r >= 1.0 && !in.heated()) {
    // Elastic: T constant, tau grows at the collision frequency.
    const double omega = theory::collision_frequency(in.gas, in.T0, 0.0, approximation);
    for (double tau : sorted) {
      h.tau.push_back(tau);
      h.t.push_back(tau / omega);
      h.T.push_back(in.T0);
      h.a2.push_back(0.0);
    }
  } else {
    // CVODE locates every requested tau as a root, at a cost that grows with the square of their
    // number; the system is autonomous, so long lists are integrated in chunks, each starting from
    // the state (T, a2) where the previous one ended, with tau and t shifted.
    constexpr std::size_t chunk = 32;
    double T_start = in.T0, a2_start = a2_initial, tau_start = 0.0, t_start = 0.0;
    for (std::size_t first = 0; first < sorted.size(); first += chunk) {
      const std::size_t last = std::min(sorted.size(), first + chunk);
      std::vector<double> points;
      for (std::size_t i = first; i < last; ++i) points.push_back(std::max(0.0, sorted[i] - tau_start));
      theory::TemperatureOdeOptions options;
      if (relaxing && approximation != theory::SonineApproximation::maxwellian) {
        options.a2_evolution = theory::A2Evolution::relaxing;
        options.a2_initial = a2_start;
      }
      const auto part = theory::integrate_temperature_at_tau(model, T_start, points, options);
      for (std::size_t k = 0; k < part.tau.size(); ++k) {
        h.tau.push_back(sorted[first + k]);
        h.t.push_back(t_start + part.t[k]);
        h.T.push_back(part.T[k]);
        h.a2.push_back(part.a2[k]);
      }
      T_start = h.T.back();
      a2_start = h.a2.back();
      tau_start = h.tau.back();
      t_start = h.t.back();
    }
  }
  // Back to the requested order.
  theory::TemperatureHistory out;
  for (double tau : taus) {
    const auto i = static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), tau) - sorted.begin());
    out.tau.push_back(tau);
    out.t.push_back(h.t[i]);
    out.T.push_back(h.T[i]);
    out.a2.push_back(h.a2[i]);
  }
  return out;
}

theory::SonineApproximation parse_approximation(const std::string& text) {
  if (text == "maxwellian" || text == "none") return theory::SonineApproximation::maxwellian;
  if (text == "linear") return theory::SonineApproximation::linear;
  if (text == "nonlinear") return theory::SonineApproximation::nonlinear;
  throw std::invalid_argument(
      fmt::format("unknown Sonine approximation \"{}\": use maxwellian, linear or nonlinear", text));
}

theory::VacfModel parse_vacf_model(const std::string& text) {
  if (text == "hard_spheres") return theory::VacfModel::hard_spheres;
  if (text == "maxwell") return theory::VacfModel::maxwell_molecules;
  throw std::invalid_argument(fmt::format("unknown collision model \"{}\": use hard_spheres or maxwell", text));
}

theory::VacfSonineClosure parse_closure(const std::string& text) {
  if (text == "none") return theory::VacfSonineClosure::none;
  if (text == "standard") return theory::VacfSonineClosure::standard;
  if (text == "modified") return theory::VacfSonineClosure::modified;
  throw std::invalid_argument(fmt::format("unknown closure \"{}\": use none, standard or modified", text));
}

}  // namespace haff::validation
