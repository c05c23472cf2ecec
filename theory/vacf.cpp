#include "theory/vacf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/preconditions.hpp"
#include "theory/temperature_ode.hpp"

namespace haff::theory {

double vacf_decay_rate(VacfModel model, int d, double r, double a2, VacfSonineClosure closure,
                       SonineApproximation approximation) {
  require_dimension(d);
  require_restitution(r);
  if (model == VacfModel::maxwell_molecules) return (1.0 + r) / (2.0 * d);
  // nu_D / omega_M from the tagged-particle collision integral, divided by the actual collision
  // rate omega/omega_M = collision_sonine_factor (tau counts actual collisions).
  const double maxwellian = (1.0 + r) / d;
  if (closure == VacfSonineClosure::none || approximation == SonineApproximation::maxwellian) return maxwellian;
  return maxwellian * tagged_particle_sonine_factor(a2, closure, approximation) /
         collision_sonine_factor(a2, approximation);
}

double free_cooling_identity_exponent(VacfModel model, int d, double r, double a2, VacfSonineClosure closure,
                                      SonineApproximation approximation) {
  require_restitution(r);
  if (r == 1.0) throw std::invalid_argument("restitution r = 1: an elastic gas does not cool, the identity is void");
  const double gamma = vacf_decay_rate(model, d, r, a2, closure, approximation);
  if (model == VacfModel::maxwell_molecules) return gamma * 2.0 * d / (1.0 - r * r);  // T ~ exp(-eps tau/(2d))
  double eps_tau = 1.0 - r * r;
  if (closure != VacfSonineClosure::none && approximation != SonineApproximation::maxwellian)
    eps_tau *= cooling_sonine_factor(a2, approximation) / collision_sonine_factor(a2, approximation);
  return gamma * d / eps_tau;
}

double velocity_autocorrelation(int d, double T_w, double gamma, double tau_w, double tau, double mass) {
  require_dimension(d);
  require_positive("temperature T(tau_w)", T_w);
  require_non_negative("decay rate gamma", gamma);
  require_non_negative("waiting time tau_w", tau_w);
  require_positive("particle mass m", mass);
  if (tau < tau_w)
    throw std::invalid_argument(fmt::format("tau = {} precedes the waiting time tau_w = {}", tau, tau_w));
  return d * T_w / mass * std::exp(-gamma * (tau - tau_w));
}

std::vector<VacfCurve> vacf_curves(const TemperatureModel& model, double T0, double gamma,
                                   std::span<const double> tau_w_points, std::span<const double> tau_points,
                                   double mass) {
  // One ODE solve on the union of all times needed.
  std::vector<double> all(tau_points.begin(), tau_points.end());
  all.insert(all.end(), tau_w_points.begin(), tau_w_points.end());
  for (double x : all) require_non_negative("collision time tau", x);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  for (std::size_t i = 1; i < tau_points.size(); ++i)
    if (tau_points[i] < tau_points[i - 1]) throw std::invalid_argument("the tau grid must be in ascending order");
  const TemperatureHistory history = integrate_temperature_at_tau(model, T0, all);
  auto at = [&](double tau) {
    const auto it = std::lower_bound(all.begin(), all.end(), tau);
    return static_cast<std::size_t>(it - all.begin());
  };

  std::vector<VacfCurve> curves;
  for (double tau_w : tau_w_points) {
    VacfCurve c;
    c.tau_w = tau_w;
    const std::size_t iw = at(tau_w);
    c.t_w = history.t[iw];
    c.T_w = history.T[iw];
    for (double tau : tau_points) {
      if (tau < tau_w) continue;
      const std::size_t i = at(tau);
      c.tau.push_back(tau);
      c.lag.push_back(tau - tau_w);
      c.t.push_back(history.t[i]);
      c.C.push_back(velocity_autocorrelation(model.d, c.T_w, gamma, tau_w, tau, mass));
      c.C_normalised.push_back(std::exp(-gamma * (tau - tau_w)));
    }
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace haff::theory
