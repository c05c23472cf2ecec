#pragma once
// Kinetic theory of a homogeneous gas of viscoelastic spheres (restitution r(g_n) of
// theory/closed_form/viscoelastic_restitution.hpp, gamma = b g_n^(1/5)), after Brilliantov &
// Poeschel, PRE 61, 5573 (2000): the granular temperature T(t) and the Sonine coefficient a2(t)
// obey coupled moment equations (first Sonine approximation, linear in a2),
//
//   dT/dt   = -(omega_M/d) m2(delta, a2) T + H,
//   da2/dt  = (2 omega_M/(d(d+2))) [(d+2)(1 + a2) m2 - m4]_linear - 2 a2 H/T,
//   dtau/dt = omega_M (1 - a2/16),
//
// with omega_M = omega_1 sqrt(T) the Maxwellian collision frequency, H the white-noise heating
// rate and m_p = mu_p/U_d the collision moments, which depend on T through delta = b v_T^(1/5),
// v_T = sqrt(2T/m): the restitution of an impact at reduced normal speed c_n is R(delta c_n^(1/5)).
// The moments are reduced to one-dimensional integrals over c_n (derived in docs/theory.md) and
// evaluated by fixed Gauss-Legendre quadrature (smooth in delta, as the stiff integrator needs);
// for a constant restitution they reproduce the closed forms of sonine.hpp. The system is
// integrated by SUNDIALS CVODE (BDF). As delta -> 0 the gas cools as T ~ t^(-5/3) and a2 -> 0.

#include <functional>
#include <span>
#include <vector>

#include "theory/statics.hpp"

namespace haff::theory {

// Which restitution enters the collision integrals.
enum class ViscoelasticLaw {
  exact,   // the contact ODE's r (tabulated), what the engine's rule uses
  series,  // 1 - C1 gamma + C2 gamma^2, Brilliantov & Poeschel's expansion (small delta only)
};

// The collision moments at linear order in a2, in units of U_d = pi^((d-1)/2)/(sqrt2 Gamma(d/2)):
// m2 = m2_0 + a2 m2_1, m4 = m4_0 + a2 m4_1.
struct LinearCollisionMoments {
  double m2[2];
  double m4[2];
};

// For any restitution given as a function of the reduced normal speed c_n = g_n/v_T (values in
// (0, 1]).
LinearCollisionMoments collision_moments_linear(int d, const std::function<double(double)>& restitution_of_cn);

// da2/dt of the moment equations above for given moments, collision frequency omega_M and H/T
// (linear in a2). Its zeros for a constant restitution are van Noije & Ernst's linear a2 (tests).
double linear_a2_rate(int d, const LinearCollisionMoments& m, double a2, double omega, double heating_over_T);

// For viscoelastic spheres at delta = b v_T^(1/5) >= 0.
LinearCollisionMoments viscoelastic_collision_moments(int d, double delta,
                                                      ViscoelasticLaw law = ViscoelasticLaw::exact);

struct ViscoelasticModel {
  Gas gas;
  double b = 0.0;        // material constant, velocity^(-1/5)
  double heating = 0.0;  // H, temperature per unit time
  ViscoelasticLaw law = ViscoelasticLaw::exact;
};

// delta = b (2T/m)^(1/10).
double viscoelastic_delta(const ViscoelasticModel& model, double T);

// Leading order in delta with a2 = 0 [Schwager & Poeschel, PRE 57, 650 (1998)]: 1 - eps^2 =
// 2 C1 delta c_n^(1/5) gives m2 = C1 2^(11/10) Gamma(21/10) delta, so dT/dt = -B T^(8/5) and
// T = T0 (1 + t/t0)^(-5/3), t0 = 5/(3 B T0^(3/5)) (free cooling, H = 0).
double viscoelastic_leading_time_scale(const ViscoelasticModel& model, double T0);
double viscoelastic_leading_temperature(const ViscoelasticModel& model, double T0, double t);

// Right-hand side of (T, a2, tau), exposed for tests.
void viscoelastic_rhs(const ViscoelasticModel& model, const double* y, double* dydt);

struct ViscoelasticHistory {
  std::vector<double> t;
  std::vector<double> T;
  std::vector<double> a2;
  std::vector<double> tau;
};

struct ViscoelasticOdeOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-13;  // on ln T, a2 and tau
  long max_steps = 1'000'000;
};

// Integrates from T(0) = T0, a2(0) = a2_0, tau(0) = 0 and reports at the times t_points
// (ascending, >= 0).
ViscoelasticHistory integrate_viscoelastic(const ViscoelasticModel& model, double T0, double a2_0,
                                           std::span<const double> t_points,
                                           const ViscoelasticOdeOptions& options = {});

// The local exponent d ln T / d ln t between the last two reported points.
double late_cooling_exponent(const ViscoelasticHistory& history);

// The heated steady state (H > 0): T and a2 where both rates vanish (Newton on ln T, a2).
struct ViscoelasticSteadyState {
  double T = 0.0;
  double a2 = 0.0;
  double delta = 0.0;
};
ViscoelasticSteadyState viscoelastic_steady_state(const ViscoelasticModel& model);

// Throws std::invalid_argument naming the offending quantity.
void validate(const ViscoelasticModel& model);

}  // namespace haff::theory
