#include "theory/cooling.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include "theory/preconditions.hpp"
#include "theory/collision_frequency.hpp"

namespace haff::theory {

RestitutionLaw constant_restitution(double r) {
  require_restitution(r);
  return [r](double) { return r; };
}

double cooling_rate(const Gas& gas, double r, double T, double a2, SonineApproximation approximation) {
  require_restitution(r);
  const double eps = 1.0 - r * r;
  return eps / gas.d * collision_frequency_maxwellian(gas, T) * cooling_sonine_factor(a2, approximation);
}

namespace {
struct LawIntegrand {
  const RestitutionLaw* law;
  double thermal_speed;  // s = sqrt(2T/m), the standard deviation of one relative-velocity component
  bool failed = false;
  double bad_value = 0.0;
  double bad_speed = 0.0;
};

// x^3 (1 - r(s x)^2) exp(-x^2/2): the impact-speed integrand in units of s. A C callback must not
// throw, so an out-of-range restitution is recorded and reported after the integration.
double law_integrand(double x, void* params) {
  auto* p = static_cast<LawIntegrand*>(params);
  const double u = p->thermal_speed * x;
  const double r = (*p->law)(u);
  if (!(r > 0.0 && r <= 1.0) && !p->failed) {
    p->failed = true;
    p->bad_value = r;
    p->bad_speed = u;
  }
  return x * x * x * (1.0 - r * r) * std::exp(-0.5 * x * x);
}
}  // namespace

double cooling_rate_maxwellian(const Gas& gas, const RestitutionLaw& law, double T) {
  validate(gas);
  require_positive("temperature T", T);
  if (!law) throw std::invalid_argument("restitution law is empty");
  const double s = std::sqrt(2.0 * T / gas.mass);
  LawIntegrand params{&law, s};
  gsl_function f{&law_integrand, &params};
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(200);
  double integral = 0.0;
  double error = 0.0;
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  const int status = gsl_integration_qagiu(&f, 0.0, 0.0, 1e-12, 200, ws, &integral, &error);
  gsl_set_error_handler(old_handler);
  gsl_integration_workspace_free(ws);
  if (params.failed)
    throw std::invalid_argument(
        fmt::format("restitution law returned r = {} at impact speed u = {}: it must lie in (0, 1]", params.bad_value,
                    params.bad_speed));
  if (status != GSL_SUCCESS)
    throw std::runtime_error(fmt::format("cooling-rate quadrature failed: {}", gsl_strerror(status)));
  const double d = gas.d;
  const double omega_d = 2.0 * std::pow(std::numbers::pi, 0.5 * d) / std::tgamma(0.5 * d);
  const double chi = contact_value(gas);
  // Int_0^inf u^3 (1 - r^2) p(u) du = s^3 / sqrt(2 pi) * integral (u = s x).
  const double moment = s * s * s / std::sqrt(2.0 * std::numbers::pi) * integral;
  return gas.mass * chi * gas.n * std::pow(gas.sigma, d - 1.0) * omega_d / (4.0 * d * T) * moment;
}

}  // namespace haff::theory
