#include "theory/rough_spheres.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "theory/collision_frequency.hpp"
#include "theory/preconditions.hpp"

namespace haff::theory {

void validate(const RoughParameters& p) {
  require_dimension(p.d);
  require_restitution(p.r);
  if (!std::isfinite(p.beta) || !(p.beta >= -1.0 && p.beta <= 1.0))
    throw std::invalid_argument(
        fmt::format("tangential restitution beta = {} is outside [-1, 1] (-1: smooth, +1: perfectly rough)", p.beta));
  if (!std::isfinite(p.q) || !(p.q > 0.0 && p.q <= 1.0))
    throw std::invalid_argument(fmt::format(
        "inertia factor q = {} is outside (0, 1] (I = q m sigma^2 / 4; 2/5 for solid spheres, 1/2 for solid disks)",
        p.q));
}

double tangential_coupling(const RoughParameters& p) {
  return p.q * (1.0 + p.beta) / (2.0 * (1.0 + p.q));
}

std::array<double, 4> rough_energy_matrix(const RoughParameters& p) {
  validate(p);
  const double d = p.d;
  const double d_rot = d * (d - 1.0) / 2.0;
  const double eta = tangential_coupling(p);
  const double b = eta * eta / p.q;
  return {-((1.0 - p.r * p.r) + 2.0 * (d - 1.0) * eta * (1.0 - eta)) / d, 2.0 * (d - 1.0) / d * b,
          2.0 * (d - 1.0) / d_rot * b, -2.0 * (d - 1.0) / d_rot * (eta / p.q) * (1.0 - eta / p.q)};
}

RoughCoolingState rough_cooling_state(const RoughParameters& p) {
  const auto M = rough_energy_matrix(p);
  RoughCoolingState s;
  if (tangential_coupling(p) == 0.0) {
    // Smooth spheres: rotation is decoupled and keeps its initial value; no asymptotic ratio.
    s.ratio = std::numeric_limits<double>::quiet_NaN();
    s.cooling_rate = -M[0];
    s.relaxation_rate = 0.0;
    return s;
  }
  // Positive root of M_tr R^2 + (M_tt - M_rr) R - M_rt = 0, in the form without cancellation.
  const double b = M[0] - M[3];
  s.ratio = 2.0 * M[2] / (b + std::sqrt(b * b + 4.0 * M[1] * M[2]));
  const double slow = M[0] + M[1] * s.ratio;
  s.cooling_rate = -slow;
  s.relaxation_rate = -((M[0] + M[3]) - slow);
  return s;
}

double rough_heated_ratio(const RoughParameters& p) {
  validate(p);
  return p.q * (1.0 + p.beta) / (1.0 + 2.0 * p.q - p.beta);
}

double rough_heated_temperature(const RoughParameters& p, const Gas& gas, double heating_rate) {
  require_positive("heating rate H", heating_rate);
  if (gas.d != p.d) throw std::invalid_argument("rough spheres: the gas and the parameters differ in dimension");
  const auto M = rough_energy_matrix(p);
  const double loss = -(M[0] + M[1] * rough_heated_ratio(p));  // per collision, per T_tr
  require_positive("translational loss per collision (r = 1 and beta = +-1 cannot reach a steady state)", loss);
  return std::pow(heating_rate / (collision_frequency_unit_temperature(gas) * loss), 2.0 / 3.0);
}

namespace {

struct RoughOde {
  std::array<double, 4> M;
  double omega_1, heating;
};

// y = (ln T_tr, rho = T_rot / T_tr, t) in the collision clock tau.
int rough_rhs(sunrealtype /*tau*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* o = static_cast<const RoughOde*>(user_data);
  const double* yy = N_VGetArrayPointer(y);
  double* out = N_VGetArrayPointer(ydot);
  const double T = std::exp(yy[0]), rho = yy[1];
  const double omega = o->omega_1 * std::sqrt(T);
  const double dlnT = o->M[0] + o->M[1] * rho + o->heating / (omega * T);
  out[0] = dlnT;
  out[1] = o->M[2] + o->M[3] * rho - rho * dlnT;
  out[2] = 1.0 / omega;
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]) ? 0 : 1;
}

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(
        fmt::format("CVODE {} failed with flag {} ({})", what, flag, CVodeGetReturnFlagName(flag)));
}

}  // namespace

RoughHistory integrate_rough(const RoughParameters& p, const Gas& gas, double T_tr0, double T_rot0,
                             std::span<const double> tau_points, double heating_rate) {
  validate(p);
  validate(gas);
  if (gas.d != p.d) throw std::invalid_argument("rough spheres: the gas and the parameters differ in dimension");
  require_positive("initial translational temperature T_tr0", T_tr0);
  require_non_negative("initial rotational temperature T_rot0", T_rot0);
  require_non_negative("heating rate H", heating_rate);
  for (std::size_t i = 0; i < tau_points.size(); ++i) {
    require_non_negative("collision time tau", tau_points[i]);
    if (i > 0 && tau_points[i] < tau_points[i - 1])
      throw std::invalid_argument(fmt::format("collision time tau must be in ascending order ({} follows {})",
                                              tau_points[i], tau_points[i - 1]));
  }
  RoughOde ode{rough_energy_matrix(p), collision_frequency_unit_temperature(gas), heating_rate};

  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(3, ctx);
  N_Vector abstol = N_VNew_Serial(3, ctx);
  SUNMatrix A = SUNDenseMatrix(3, 3, ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(y, A, ctx);
  void* mem = CVodeCreate(CV_BDF, ctx);
  const auto release = [&] {
    if (mem != nullptr) CVodeFree(&mem);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (A != nullptr) SUNMatDestroy(A);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    SUNContext_Free(&ctx);
  };
  RoughHistory h;
  try {
    if (y == nullptr || abstol == nullptr || A == nullptr || ls == nullptr || mem == nullptr)
      throw std::runtime_error("CVODE: cannot allocate the rough-sphere integrator");
    NV_Ith_S(y, 0) = std::log(T_tr0);
    NV_Ith_S(y, 1) = T_rot0 / T_tr0;
    NV_Ith_S(y, 2) = 0.0;
    NV_Ith_S(abstol, 0) = 1e-13;  // on ln T_tr: relative accuracy of T_tr
    NV_Ith_S(abstol, 1) = 1e-13;
    NV_Ith_S(abstol, 2) = 1e-13 / (ode.omega_1 * std::sqrt(T_tr0));
    check(CVodeInit(mem, rough_rhs, 0.0, y), "CVodeInit");
    check(CVodeSetUserData(mem, &ode), "CVodeSetUserData");
    check(CVodeSVtolerances(mem, 1e-10, abstol), "CVodeSVtolerances");
    check(CVodeSetLinearSolver(mem, ls, A), "CVodeSetLinearSolver");
    check(CVodeSetMaxNumSteps(mem, 1'000'000), "CVodeSetMaxNumSteps");
    for (double tau_i : tau_points) {
      if (tau_i > 0.0) {
        double reached = 0.0;
        check(CVode(mem, tau_i, y, &reached, CV_NORMAL), "CVode");
      }
      const double T = std::exp(NV_Ith_S(y, 0));
      h.tau.push_back(tau_i);
      h.T_tr.push_back(T);
      h.T_rot.push_back(NV_Ith_S(y, 1) * T);
      h.t.push_back(NV_Ith_S(y, 2));
    }
  } catch (...) {
    release();
    throw;
  }
  release();
  return h;
}

}  // namespace haff::theory
