#include "theory/haff_law.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/preconditions.hpp"

namespace haff::theory {

double haff_time_scale(const TemperatureModel& model, double T0) {
  validate(model);
  require_positive("initial temperature T0", T0);
  const double c = model.cooling_coefficient();
  if (c == 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / (c * std::sqrt(T0));
}

double haff_temperature_at_time(const TemperatureModel& model, double T0, double t) {
  require_non_negative("time t", t);
  const double t0 = haff_time_scale(model, T0);
  if (std::isinf(t0)) return T0;
  const double x = 1.0 + t / t0;
  return T0 / (x * x);
}

double haff_temperature_at_tau(const TemperatureModel& model, double T0, double tau) {
  validate(model);
  require_positive("initial temperature T0", T0);
  require_non_negative("collision time tau", tau);
  return T0 * std::exp(-model.eps_tau() * tau / model.d);
}

double haff_tau_at_time(const TemperatureModel& model, double T0, double t) {
  require_non_negative("time t", t);
  const double t0 = haff_time_scale(model, T0);
  const double w0 = model.collision_coefficient() * std::sqrt(T0);  // initial collision rate
  if (std::isinf(t0)) return w0 * t;                                // elastic: tau grows linearly
  // (2d/eps_tau) ln(1 + t/t0) = w0 t0 ln(1 + t/t0): written with w0 t0 to stay exact as eps -> 0.
  return w0 * t0 * std::log1p(t / t0);
}

double haff_time_at_tau(const TemperatureModel& model, double T0, double tau) {
  require_non_negative("collision time tau", tau);
  const double t0 = haff_time_scale(model, T0);
  const double w0 = model.collision_coefficient() * std::sqrt(T0);
  if (std::isinf(t0)) return tau / w0;
  return t0 * std::expm1(tau / (w0 * t0));
}

double heated_steady_temperature(const TemperatureModel& model) {
  validate(model);
  if (!(model.heating > 0.0))
    throw std::invalid_argument("heating rate H = 0: a freely cooling gas has no steady temperature");
  if (model.r == 1.0)
    throw std::invalid_argument("restitution r = 1: an elastic gas under heating warms forever, no steady state");
  return std::pow(model.heating / model.cooling_coefficient(), 2.0 / 3.0);
}

double heated_temperature_at_tau(const TemperatureModel& model, double T0, double tau) {
  require_positive("initial temperature T0", T0);
  require_non_negative("collision time tau", tau);
  const double Ts = heated_steady_temperature(model);
  const double ys = std::pow(Ts, 1.5);
  const double y0 = std::pow(T0, 1.5);
  const double k = 1.5 * model.eps_tau() / model.d;
  return std::pow(ys + (y0 - ys) * std::exp(-k * tau), 2.0 / 3.0);
}

namespace {
// R(s) = Int_0^w [(1+u)^(-1/3) - 1]/u du with s = (1 + w)^(1/3); R(1) = 0.
double relaxation_time_correction(double s) {
  const double sqrt3 = std::sqrt(3.0);
  return -1.5 * std::log((s * s + s + 1.0) / 3.0) +
         sqrt3 * (std::atan((2.0 * s + 1.0) / sqrt3) - std::numbers::pi / 3.0);
}
}  // namespace

double heated_time_at_tau(const TemperatureModel& model, double T0, double tau) {
  require_positive("initial temperature T0", T0);
  require_non_negative("collision time tau", tau);
  const double Ts = heated_steady_temperature(model);
  const double k = 1.5 * model.eps_tau() / model.d;
  const double s0 = std::sqrt(T0 / Ts);
  const double s = std::sqrt(heated_temperature_at_tau(model, T0, tau) / Ts);
  const double rate_s = model.collision_coefficient() * std::sqrt(Ts);  // collision rate at Ts
  return (tau + (relaxation_time_correction(s0) - relaxation_time_correction(s)) / k) / rate_s;
}

double closed_form_temperature_at_tau(const TemperatureModel& model, double T0, double tau) {
  return model.heating > 0.0 ? heated_temperature_at_tau(model, T0, tau) : haff_temperature_at_tau(model, T0, tau);
}

double closed_form_time_at_tau(const TemperatureModel& model, double T0, double tau) {
  return model.heating > 0.0 ? heated_time_at_tau(model, T0, tau) : haff_time_at_tau(model, T0, tau);
}

}  // namespace haff::theory
