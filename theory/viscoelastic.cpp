#include "theory/viscoelastic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <gsl/gsl_integration.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "theory/closed_form/collisions.hpp"
#include "theory/closed_form/viscoelastic_restitution.hpp"
#include "theory/closed_form/viscoelastic_table.hpp"
#include "theory/preconditions.hpp"

namespace haff::theory {

namespace {

// Composite Gauss-Legendre nodes in s, c_n = s^5 (so c_n^(1/5) = s and the restitution is smooth
// in s), s in [0, 16^(1/5)]: exp(-c_n^2/2) < 1e-55 beyond. 8 panels of 32 points: the constant-
// restitution moments agree with their closed forms to 1e-13 (tests).
struct QuadratureNode {
  double cn;      // reduced normal speed
  double weight;  // includes dc_n/ds = 5 s^4
};

const std::vector<QuadratureNode>& quadrature_nodes() {
  static const std::vector<QuadratureNode> nodes = [] {
    constexpr int panels = 8;
    constexpr std::size_t points = 32;
    const double s_max = std::pow(16.0, 0.2);
    gsl_integration_glfixed_table* table = gsl_integration_glfixed_table_alloc(points);
    std::vector<QuadratureNode> out;
    for (int p = 0; p < panels; ++p) {
      const double a = s_max * p / panels, b = s_max * (p + 1) / panels;
      for (std::size_t i = 0; i < points; ++i) {
        double s = 0.0, w = 0.0;
        gsl_integration_glfixed_point(a, b, i, &s, &w, table);
        out.push_back({std::pow(s, 5.0), w * 5.0 * std::pow(s, 4.0)});
      }
    }
    gsl_integration_glfixed_table_free(table);
    return out;
  }();
  return nodes;
}

// The reduction of the collision moments (docs/theory.md, "Viscoelastic spheres"): with the pair
// velocities C = (c1 + c2)/2 and c = c1 - c2, independent Gaussians at the Maxwellian level, the
// centre-of-mass C and the tangential part of c are integrated analytically, leaving c_n.
template <class Restitution>
LinearCollisionMoments reduced_moments(int d, Restitution&& restitution) {
  const double dd = d, k = dd - 1.0;
  double m2_0 = 0.0, m2_1 = 0.0, m4_0 = 0.0, m4_1 = 0.0;
  for (const QuadratureNode& node : quadrature_nodes()) {
    const double x = node.cn, u = x * x;
    const double g = node.weight * std::exp(-0.5 * u);
    const double e = restitution(x);
    const double loss = 1.0 - e * e;  // 1 - eps^2
    const double D = -loss * u;       // change of c^2 in the collision
    const double hermite = u * u - 6.0 * u + 3.0;
    // Moments of q = c^2/4 over the tangential components (chi-square with k degrees).
    const double q1 = (u + k) / 4.0;
    const double q2 = (u * u + 2.0 * u * k + k * (k + 2.0)) / 16.0;
    const double q3 = (u * u * u + 3.0 * u * u * k + 3.0 * u * k * (k + 2.0) + k * (k + 2.0) * (k + 4.0)) / 64.0;
    const double c0 = (dd + 2.0) * (dd - 4.0) / 64.0;
    const double a1 = q3 - (dd + 4.0) * q2 / 4.0 + (dd + 2.0) * (4.0 - dd) * q1 / 16.0 + dd * c0;
    const double a3 = q2 / 4.0 + (4.0 - dd) * q1 / 8.0 + c0;
    const double a4 = q2 / 4.0 - dd * q1 / 8.0 + u / 8.0 + c0;
    const double b0 = (u + 2.0 * dd - 1.0) * D / 4.0 + D * D / 8.0 + u * ((1.0 + e) * (1.0 + e) / 2.0 - (1.0 + e));
    const double b1 =
        D * a1 + D * D * hermite / 128.0 - 4.0 * (1.0 + e) * u * a3 + 2.0 * (1.0 + e) * (1.0 + e) * u * a4;
    m2_0 += g * 0.5 * x * u * loss;
    m2_1 += g * x * u * loss * hermite / 32.0;
    m4_0 -= g * x * b0;
    m4_1 -= g * x * b1;
  }
  return {{m2_0, m2_1}, {m4_0, m4_1}};
}

}  // namespace

LinearCollisionMoments collision_moments_linear(int d, const std::function<double(double)>& restitution_of_cn) {
  require_dimension(d);
  return reduced_moments(d, restitution_of_cn);
}

LinearCollisionMoments viscoelastic_collision_moments(int d, double delta, ViscoelasticLaw law) {
  require_dimension(d);
  require_non_negative("viscoelastic delta", delta);
  if (law == ViscoelasticLaw::series)
    return reduced_moments(
        d, [delta](double cn) { return closed_form::viscoelastic_restitution_series(delta * std::pow(cn, 0.2)); });
  const auto& table = closed_form::viscoelastic_restitution_table();
  const double root_delta = std::sqrt(delta);
  return reduced_moments(d, [&](double cn) { return table.at_sqrt_gamma(root_delta * std::pow(cn, 0.1)); });
}

void validate(const ViscoelasticModel& model) {
  validate(model.gas);
  if (!(model.b >= 0.0) || !std::isfinite(model.b))
    throw std::invalid_argument(fmt::format("viscoelastic material constant b = {} must be finite and >= 0", model.b));
  require_non_negative("heating rate H", model.heating);
}

double viscoelastic_delta(const ViscoelasticModel& model, double T) {
  return model.b * std::pow(2.0 * T / model.gas.mass, 0.1);
}

double linear_a2_rate(int d, const LinearCollisionMoments& m, double a2, double omega, double heating_over_T) {
  const double dd = d;
  // (d+2)(1 + a2) m2 - m4 at linear order in a2.
  const double balance = (dd + 2.0) * (m.m2[0] + a2 * (m.m2[0] + m.m2[1])) - (m.m4[0] + a2 * m.m4[1]);
  return (2.0 * omega / (dd * (dd + 2.0))) * balance - 2.0 * a2 * heating_over_T;
}

double viscoelastic_leading_time_scale(const ViscoelasticModel& model, double T0) {
  validate(model);
  require_positive("initial temperature T0", T0);
  const Gas& g = model.gas;
  const double m2_per_delta = closed_form::viscoelastic_c1() * std::pow(2.0, 1.1) * std::tgamma(2.1);
  // dT/dt = -(omega_1 sqrt(T)/d) m2_per_delta b (2T/m)^(1/10) T = -B T^(8/5).
  const double B = closed_form::collision_frequency_at_unit_temperature(g.d, g.n, g.sigma, g.mass) * m2_per_delta *
                   model.b * std::pow(2.0 / g.mass, 0.1) / g.d;
  return 5.0 / (3.0 * B * std::pow(T0, 0.6));
}

double viscoelastic_leading_temperature(const ViscoelasticModel& model, double T0, double t) {
  return T0 * std::pow(1.0 + t / viscoelastic_leading_time_scale(model, T0), -5.0 / 3.0);
}

void viscoelastic_rhs(const ViscoelasticModel& model, const double* y, double* dydt) {
  const double T = y[0], a2 = y[1];
  const int d = model.gas.d;
  const double dd = d;
  const auto m = viscoelastic_collision_moments(d, viscoelastic_delta(model, T), model.law);
  const double omega =
      closed_form::collision_frequency_at_unit_temperature(d, model.gas.n, model.gas.sigma, model.gas.mass) *
      std::sqrt(T);
  const double m2 = m.m2[0] + a2 * m.m2[1];
  dydt[0] = -(omega / dd) * m2 * T + model.heating;
  dydt[1] = linear_a2_rate(d, m, a2, omega, model.heating / T);
  dydt[2] = omega * (1.0 - a2 / 16.0);
}

namespace {

// CVODE integrates (ln T, a2, tau).
int cvode_rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* model = static_cast<const ViscoelasticModel*>(user_data);
  const double* yy = N_VGetArrayPointer(y);
  const double state[3] = {std::exp(yy[0]), yy[1], yy[2]};
  double rate[3];
  viscoelastic_rhs(*model, state, rate);
  double* out = N_VGetArrayPointer(ydot);
  out[0] = rate[0] / state[0];
  out[1] = rate[1];
  out[2] = rate[2];
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::abs(yy[1]) < 1.0 ? 0 : 1;  // 1: retry smaller
}

void check_flag(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(
        fmt::format("CVODE {} failed with flag {} ({})", what, flag, CVodeGetReturnFlagName(flag)));
}

// RAII owner of the CVODE objects.
class Solver {
 public:
  Solver(const ViscoelasticModel& model, double T0, double a2_0, const ViscoelasticOdeOptions& options) {
    check_flag(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(3, ctx_);
    if (y_ == nullptr) throw std::runtime_error("CVODE: cannot allocate vectors");
    NV_Ith_S(y_, 0) = std::log(T0);
    NV_Ith_S(y_, 1) = a2_0;
    NV_Ith_S(y_, 2) = 0.0;
    mem_ = CVodeCreate(CV_BDF, ctx_);
    if (mem_ == nullptr) throw std::runtime_error("CVODE: CVodeCreate failed");
    check_flag(CVodeInit(mem_, cvode_rhs, 0.0, y_), "CVodeInit");
    check_flag(CVodeSetUserData(mem_, const_cast<ViscoelasticModel*>(&model)), "CVodeSetUserData");
    check_flag(CVodeSStolerances(mem_, options.relative_tolerance, options.absolute_tolerance), "CVodeSStolerances");
    A_ = SUNDenseMatrix(3, 3, ctx_);
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
    if (A_ == nullptr || ls_ == nullptr) throw std::runtime_error("CVODE: cannot allocate the dense solver");
    check_flag(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    check_flag(CVodeSetMaxNumSteps(mem_, options.max_steps), "CVodeSetMaxNumSteps");
    const double omega0 = closed_form::collision_frequency_at_unit_temperature(model.gas.d, model.gas.n,
                                                                               model.gas.sigma, model.gas.mass) *
                          std::sqrt(T0);
    check_flag(CVodeSetInitStep(mem_, 1e-6 / omega0), "CVodeSetInitStep");
  }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  ~Solver() {
    if (mem_ != nullptr) CVodeFree(&mem_);
    if (ls_ != nullptr) SUNLinSolFree(ls_);
    if (A_ != nullptr) SUNMatDestroy(A_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (ctx_ != nullptr) SUNContext_Free(&ctx_);
  }
  void* mem() { return mem_; }
  N_Vector y() { return y_; }

 private:
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
};

}  // namespace

ViscoelasticHistory integrate_viscoelastic(const ViscoelasticModel& model, double T0, double a2_0,
                                           std::span<const double> t_points, const ViscoelasticOdeOptions& options) {
  validate(model);
  require_positive("initial temperature T0", T0);
  if (!(std::abs(a2_0) < 1.0)) throw std::invalid_argument(fmt::format("initial a2 = {} is outside (-1, 1)", a2_0));
  for (std::size_t i = 0; i < t_points.size(); ++i) {
    require_non_negative("time t", t_points[i]);
    if (i > 0 && t_points[i] < t_points[i - 1])
      throw std::invalid_argument(
          fmt::format("time t must be in ascending order ({} follows {})", t_points[i], t_points[i - 1]));
  }
  ViscoelasticHistory h;
  Solver solver(model, T0, a2_0, options);
  double t = 0.0;
  for (double t_i : t_points) {
    if (t_i > 0.0) check_flag(CVode(solver.mem(), t_i, solver.y(), &t, CV_NORMAL), "CVode");
    h.t.push_back(t_i);
    h.T.push_back(t_i > 0.0 ? std::exp(NV_Ith_S(solver.y(), 0)) : T0);
    h.a2.push_back(t_i > 0.0 ? NV_Ith_S(solver.y(), 1) : a2_0);
    h.tau.push_back(t_i > 0.0 ? NV_Ith_S(solver.y(), 2) : 0.0);
  }
  return h;
}

double late_cooling_exponent(const ViscoelasticHistory& h) {
  const std::size_t n = h.t.size();
  if (n < 2 || !(h.t[n - 2] > 0.0))
    throw std::invalid_argument("the late cooling exponent needs two reported times > 0");
  return std::log(h.T[n - 1] / h.T[n - 2]) / std::log(h.t[n - 1] / h.t[n - 2]);
}

ViscoelasticSteadyState viscoelastic_steady_state(const ViscoelasticModel& model) {
  validate(model);
  require_positive("heating rate H", model.heating);
  if (!(model.b > 0.0)) throw std::invalid_argument("the heated steady state needs a material constant b > 0");
  // Rates in (ln T, a2).
  auto rates = [&](double lnT, double a2) {
    const double y[3] = {std::exp(lnT), a2, 0.0};
    double r[3];
    viscoelastic_rhs(model, y, r);
    return std::array<double, 2>{r[0] / y[0], r[1]};
  };
  // Start: the Maxwellian balance (a2 = 0), whose cooling grows monotonically with T, by bisection
  // in ln T.
  double lo = std::log(1e-300), hi = std::log(1e300);
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (rates(mid, 0.0)[0] > 0.0 ? lo : hi) = mid;
  }
  double lnT = 0.5 * (lo + hi), a2 = 0.0;
  // Newton with a finite-difference Jacobian.
  for (int it = 0; it < 50; ++it) {
    const auto f = rates(lnT, a2);
    const double h1 = 1e-6, h2 = 1e-6;
    const auto fx = rates(lnT + h1, a2), fy = rates(lnT, a2 + h2);
    const double j11 = (fx[0] - f[0]) / h1, j21 = (fx[1] - f[1]) / h1;
    const double j12 = (fy[0] - f[0]) / h2, j22 = (fy[1] - f[1]) / h2;
    const double det = j11 * j22 - j12 * j21;
    const double dx = (f[0] * j22 - f[1] * j12) / det, dy = (j11 * f[1] - j21 * f[0]) / det;
    lnT -= dx;
    a2 -= dy;
    if (std::abs(dx) < 1e-14 && std::abs(dy) < 1e-14) break;
  }
  const auto f = rates(lnT, a2);
  const double scale = std::abs(rates(lnT, a2)[0]) + model.heating / std::exp(lnT);
  if (!(std::abs(f[0]) < 1e-9 * scale) || !std::isfinite(a2))
    throw std::runtime_error("viscoelastic steady state: Newton's method did not converge");
  return {std::exp(lnT), a2, viscoelastic_delta(model, std::exp(lnT))};
}

}  // namespace haff::theory
