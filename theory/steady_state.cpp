#include "theory/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "theory/collision_frequency.hpp"
#include "theory/preconditions.hpp"
#include "theory/temperature_model.hpp"

namespace haff::theory {

namespace {
struct BalanceData {
  double log_heating;
  const CoolingLaw* zeta;
  bool failed = false;
};

// ln H - ln(zeta(T) T) at T = exp(x): decreasing in x, zero at the steady state.
double balance(double x, void* params) {
  auto* p = static_cast<BalanceData*>(params);
  const double T = std::exp(x);
  double loss = 0.0;
  try {
    loss = (*p->zeta)(T)*T;
  } catch (...) {  // a C callback must not throw; report after the solver returns
    p->failed = true;
    return GSL_NAN;
  }
  if (!(loss > 0.0)) {
    p->failed = true;
    return GSL_NAN;
  }
  return p->log_heating - std::log(loss);
}
}  // namespace

double solve_steady_temperature(double heating_rate, const CoolingLaw& zeta, double T_guess) {
  require_positive("heating rate H", heating_rate);
  require_positive("initial guess of the steady temperature", T_guess);
  if (!zeta) throw std::invalid_argument("cooling law is empty");
  BalanceData data{std::log(heating_rate), &zeta};
  gsl_function f{&balance, &data};
  // Bracket the root: move outward from ln T_guess by ln 10 until the sign changes.
  double lo = std::log(T_guess);
  double hi = lo;
  double f_lo = balance(lo, &data);
  double f_hi = f_lo;
  if (data.failed) throw std::invalid_argument(fmt::format("cooling law is not positive at T = {}", T_guess));
  const double step = std::log(10.0);
  for (int i = 0; i < 200 && f_lo * f_hi > 0.0; ++i) {
    if (f_lo > 0.0) {  // heating beats cooling: Ts is higher
      lo = hi;
      f_lo = f_hi;
      hi += step;
      f_hi = balance(hi, &data);
    } else {
      hi = lo;
      f_hi = f_lo;
      lo -= step;
      f_lo = balance(lo, &data);
    }
    if (data.failed) throw std::invalid_argument("cooling law is not positive while bracketing the steady state");
  }
  if (f_lo == 0.0) return std::exp(lo);
  if (f_hi == 0.0) return std::exp(hi);
  if (f_lo * f_hi > 0.0)
    throw std::runtime_error(fmt::format(
        "steady state not bracketed: the cooling rate zeta(T) T does not cross the heating rate {:.6g} for T between "
        "{:.3g} and {:.3g} (parameters too extreme for a steady state in floating point)",
        heating_rate, std::exp(std::min(lo, hi)), std::exp(std::max(lo, hi))));

  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  int status = gsl_root_fsolver_set(solver, &f, lo, hi);
  double root = 0.5 * (lo + hi);
  // Converged when the bracket on ln T is below 1e-14 (a relative accuracy of T near 1e-14).
  bool converged = false;
  for (int iter = 0; status == GSL_SUCCESS && iter < 200 && !converged; ++iter) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    const double a = gsl_root_fsolver_x_lower(solver), b = gsl_root_fsolver_x_upper(solver);
    // For |ln T| beyond about 100 the doubles near ln T are further apart than 1e-14: a bracket a
    // few of them wide is then as converged as it can be.
    converged = gsl_root_test_interval(a, b, 1e-14, 0.0) == GSL_SUCCESS ||
                std::abs(b - a) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
  }
  gsl_set_error_handler(old_handler);
  gsl_root_fsolver_free(solver);
  if (data.failed) throw std::runtime_error("cooling law failed during the steady-state root search");
  if (!converged)
    throw std::runtime_error(
        fmt::format("steady-state root search did not converge{} (T between {:.6g} and {:.6g})",
                    status == GSL_SUCCESS ? " in 200 iterations" : ": " + std::string(gsl_strerror(status)),
                    std::exp(lo), std::exp(hi)));
  return std::exp(root);
}

SteadyState steady_state(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                         SonineApproximation approximation) {
  validate(gas);
  require_restitution(r);
  if (r == 1.0)
    throw std::invalid_argument("restitution r = 1: an elastic gas under heating warms forever, no steady state");
  const double H = heating_rate(heating, gas.mass);
  if (!(H > 0.0)) throw std::invalid_argument("noise amplitude A = 0: without heating there is no steady state");
  const TemperatureModel model = make_temperature_model(gas, r, heating, approximation, A2Source::white_noise);

  SteadyState s;
  s.a2 = model.a2;
  s.heating_rate = H;
  s.eps_tau = model.eps_tau();
  const CoolingLaw zeta = [&](double T) { return cooling_rate(gas, r, T, model.a2, approximation); };
  const CoolingLaw zeta_m = [&](double T) { return cooling_rate(gas, r, T, 0.0, SonineApproximation::maxwellian); };
  s.Ts = solve_steady_temperature(H, zeta);
  s.Ts_maxwellian = solve_steady_temperature(H, zeta_m);
  // zeta T = c T^(3/2): d(zeta T)/dT = (3/2) zeta; per collision divide by omega(Ts).
  s.relaxation_rate_t = 1.5 * zeta(s.Ts);
  s.omega_Ts = collision_frequency(gas, s.Ts, model.a2, approximation);
  s.omega_Ts_maxwellian = collision_frequency_maxwellian(gas, s.Ts);
  s.relaxation_rate_tau = s.relaxation_rate_t / s.omega_Ts;
  s.mean_free_time = 1.0 / s.omega_Ts;
  s.mean_free_path = mean_free_path(gas, model.a2, approximation);
  return s;
}

double steady_temperature_for_law(const Gas& gas, const RestitutionLaw& law, const WhiteNoiseHeating& heating,
                                  double T_guess) {
  const double H = heating_rate(heating, gas.mass);
  const CoolingLaw zeta = [&](double T) { return cooling_rate_maxwellian(gas, law, T); };
  return solve_steady_temperature(H, zeta, T_guess);
}

}  // namespace haff::theory
