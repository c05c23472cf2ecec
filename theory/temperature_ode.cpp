#include "theory/temperature_ode.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "theory/preconditions.hpp"
#include "theory/haff_law.hpp"
#include "theory/sonine.hpp"

namespace haff::theory {

void temperature_rhs(const TemperatureModel& model, A2Evolution evolution, const double* y, double* dydt) {
  const double T = y[0];
  const double sqrtT = std::sqrt(T);
  if (evolution == A2Evolution::constant) {
    dydt[0] = -model.cooling_coefficient() * T * sqrtT + model.heating;
    dydt[1] = model.collision_coefficient() * sqrtT;
    return;
  }
  // Relaxing a2: every Sonine factor with its a2^2 terms (the moment equations are exact in a2
  // for the truncated distribution).
  const double a2 = y[2];
  const auto m = collision_moment_coefficients(model.d, model.r);
  const double m2 = m.mu2[0] + a2 * (m.mu2[1] + a2 * m.mu2[2]);
  const double m4 = m.mu4[0] + a2 * (m.mu4[1] + a2 * m.mu4[2]);
  const double omega_m = model.omega_1 * sqrtT;
  const double d = model.d;
  // dT/dt = -(omega_M/d) m2 T + H, m2 = eps (1 + 3a2/32)^2 (the mu_2 balance, docs/theory.md).
  const double dTdt = -(omega_m / d) * m2 * T + model.heating;
  dydt[0] = dTdt;
  dydt[1] = omega_m * collision_sonine_factor(a2, SonineApproximation::nonlinear);
  dydt[2] = -(2.0 * omega_m / (d * (d + 2.0))) * (m4 - (d + 2.0) * m2) - 2.0 * a2 * dTdt / T;
}

namespace {

struct OdeData {
  const TemperatureModel* model;
  A2Evolution evolution;
  const std::vector<double>* tau_targets;  // root functions tau - tau_i
};

// CVODE integrates (ln T, tau[, a2]): ln T keeps the relative accuracy of T uniform, also deep in
// free cooling where T falls by many orders of magnitude.
int cvode_rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* data = static_cast<const OdeData*>(user_data);
  const double* yy = N_VGetArrayPointer(y);
  double state[3] = {std::exp(yy[0]), yy[1], N_VGetLength(y) == 3 ? yy[2] : 0.0};
  double rate[3] = {0.0, 0.0, 0.0};
  temperature_rhs(*data->model, data->evolution, state, rate);
  double* out = N_VGetArrayPointer(ydot);
  out[0] = rate[0] / state[0];
  out[1] = rate[1];
  if (N_VGetLength(y) == 3) out[2] = rate[2];
  return std::isfinite(out[0]) && std::isfinite(out[1]) ? 0 : 1;  // recoverable: CVODE retries smaller
}

int cvode_roots(sunrealtype /*t*/, N_Vector y, sunrealtype* gout, void* user_data) {
  const auto* data = static_cast<const OdeData*>(user_data);
  const double tau = NV_Ith_S(y, 1);
  const auto& targets = *data->tau_targets;
  for (std::size_t i = 0; i < targets.size(); ++i) gout[i] = tau - targets[i];
  return 0;
}

void check_flag(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(
        fmt::format("CVODE {} failed with flag {} ({})", what, flag, CVodeGetReturnFlagName(flag)));
}

// RAII owner of the CVODE objects.
class CvodeSolver {
 public:
  CvodeSolver(const TemperatureModel& model, double T0, const TemperatureOdeOptions& options, OdeData& data,
              int n_roots)
      : n_(options.a2_evolution == A2Evolution::relaxing ? 3 : 2) {
    check_flag(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(n_, ctx_);
    abstol_ = N_VNew_Serial(n_, ctx_);
    if (y_ == nullptr || abstol_ == nullptr) throw std::runtime_error("CVODE: cannot allocate vectors");
    NV_Ith_S(y_, 0) = std::log(T0);
    NV_Ith_S(y_, 1) = 0.0;
    NV_Ith_S(abstol_, 0) = options.absolute_tolerance;  // on ln T: a relative tolerance on T
    NV_Ith_S(abstol_, 1) = options.absolute_tolerance;
    if (n_ == 3) {
      NV_Ith_S(y_, 2) = options.a2_initial;
      NV_Ith_S(abstol_, 2) = options.absolute_tolerance;
    }
    mem_ = CVodeCreate(CV_BDF, ctx_);
    if (mem_ == nullptr) throw std::runtime_error("CVODE: CVodeCreate failed");
    check_flag(CVodeInit(mem_, cvode_rhs, 0.0, y_), "CVodeInit");
    check_flag(CVodeSetUserData(mem_, &data), "CVodeSetUserData");
    check_flag(CVodeSVtolerances(mem_, options.relative_tolerance, abstol_), "CVodeSVtolerances");
    A_ = SUNDenseMatrix(n_, n_, ctx_);
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
    if (A_ == nullptr || ls_ == nullptr) throw std::runtime_error("CVODE: cannot allocate the dense solver");
    check_flag(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    check_flag(CVodeSetMaxNumSteps(mem_, options.max_steps), "CVodeSetMaxNumSteps");
    // The first step is a small fraction of a mean free time.
    const double omega0 = model.omega_1 * std::sqrt(T0);
    check_flag(CVodeSetInitStep(mem_, 1e-6 / omega0), "CVodeSetInitStep");
    if (n_roots > 0) {
      check_flag(CVodeRootInit(mem_, n_roots, cvode_roots), "CVodeRootInit");
      std::vector<int> directions(static_cast<std::size_t>(n_roots), 1);  // tau only increases
      check_flag(CVodeSetRootDirection(mem_, directions.data()), "CVodeSetRootDirection");
    }
  }
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;
  ~CvodeSolver() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (A_ != nullptr) SUNMatDestroy(A_);
    if (abstol_ != nullptr) N_VDestroy(abstol_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }

  void* mem() { return mem_; }
  N_Vector y() { return y_; }
  int size() const { return n_; }

 private:
  int n_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector abstol_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
};

void require_ascending(std::span<const double> points, const char* name) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_non_negative(name, points[i]);
    if (i > 0 && points[i] < points[i - 1])
      throw std::invalid_argument(
          fmt::format("{} must be in ascending order ({} follows {})", name, points[i], points[i - 1]));
  }
}

void record(TemperatureHistory& h, double t, N_Vector y, const TemperatureModel& model, int n) {
  h.t.push_back(t);
  h.T.push_back(std::exp(NV_Ith_S(y, 0)));
  h.tau.push_back(NV_Ith_S(y, 1));
  h.a2.push_back(n == 3 ? NV_Ith_S(y, 2) : model.a2);
}

void check_inputs(const TemperatureModel& model, double T0, const TemperatureOdeOptions& options) {
  validate(model);
  require_positive("initial temperature T0", T0);
  require_positive("relative tolerance", options.relative_tolerance);
  require_positive("absolute tolerance", options.absolute_tolerance);
  if (options.a2_evolution == A2Evolution::relaxing && !(std::abs(options.a2_initial) < 1.0))
    throw std::invalid_argument(fmt::format("initial a2 = {} is outside (-1, 1)", options.a2_initial));
}

}  // namespace

TemperatureHistory integrate_temperature_at_tau(const TemperatureModel& model, double T0,
                                                std::span<const double> tau_points,
                                                const TemperatureOdeOptions& options) {
  check_inputs(model, T0, options);
  require_ascending(tau_points, "collision time tau");
  TemperatureHistory history;
  // Points at tau = 0 are the initial state; the rest are roots of tau - tau_i.
  std::size_t first = 0;
  const double a2_0 = options.a2_evolution == A2Evolution::relaxing ? options.a2_initial : model.a2;
  while (first < tau_points.size() && tau_points[first] == 0.0) {
    history.tau.push_back(0.0);
    history.t.push_back(0.0);
    history.T.push_back(T0);
    history.a2.push_back(a2_0);
    ++first;
  }
  if (first == tau_points.size()) return history;
  const std::vector<double> targets(tau_points.begin() + static_cast<std::ptrdiff_t>(first), tau_points.end());

  OdeData data{&model, options.a2_evolution, &targets};
  CvodeSolver solver(model, T0, options, data, static_cast<int>(targets.size()));

  // An upper bound on the time needed, from the closed form with the initial a2 (or none):
  // generous, and extended if ever reached before the last root.
  const double tau_max = targets.back();
  double t_out;
  if (model.heating > 0.0 && model.r < 1.0) {
    t_out = 4.0 * closed_form_time_at_tau(model, T0, tau_max) + 10.0 / (model.omega_1 * std::sqrt(T0));
  } else {
    t_out = 4.0 * haff_time_at_tau(model, T0, tau_max) + 10.0 / (model.omega_1 * std::sqrt(T0));
  }
  std::vector<int> found(targets.size());
  std::size_t next = 0;
  double t = 0.0;
  while (next < targets.size()) {
    const int flag = CVode(solver.mem(), t_out, solver.y(), &t, CV_NORMAL);
    check_flag(flag, "CVode");
    if (flag == CV_ROOT_RETURN) {
      check_flag(CVodeGetRootInfo(solver.mem(), found.data()), "CVodeGetRootInfo");
      // Roots come in ascending order of tau; report every target crossed at this instant.
      while (next < targets.size() && (found[next] != 0 || targets[next] <= NV_Ith_S(solver.y(), 1))) {
        record(history, t, solver.y(), model, solver.size());
        history.tau.back() = targets[next];  // the root is tau_i to CVODE's root tolerance
        ++next;
      }
    } else {
      t_out *= 2.0;  // reached the bound before the last tau: extend it
    }
  }
  return history;
}

TemperatureHistory integrate_temperature_at_time(const TemperatureModel& model, double T0,
                                                 std::span<const double> t_points,
                                                 const TemperatureOdeOptions& options) {
  check_inputs(model, T0, options);
  require_ascending(t_points, "time t");
  TemperatureHistory history;
  const std::vector<double> no_targets;
  OdeData data{&model, options.a2_evolution, &no_targets};
  CvodeSolver solver(model, T0, options, data, 0);
  double t = 0.0;
  for (double t_i : t_points) {
    if (t_i == 0.0) {
      history.t.push_back(0.0);
      history.T.push_back(T0);
      history.tau.push_back(0.0);
      history.a2.push_back(options.a2_evolution == A2Evolution::relaxing ? options.a2_initial : model.a2);
      continue;
    }
    check_flag(CVode(solver.mem(), t_i, solver.y(), &t, CV_NORMAL), "CVode");
    record(history, t_i, solver.y(), model, solver.size());
  }
  return history;
}

}  // namespace haff::theory
