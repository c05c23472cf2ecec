// Kinetic theory of viscoelastic spheres (theory/viscoelastic.hpp): the reduced collision
// moments against the closed forms of constant restitution and an independent quadrature, the
// cooling law (leading order, t^(-5/3)), a2(t), CVODE against GSL's Runge-Kutta, and the heated
// steady state.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "theory/closed_form/sonine.hpp"
#include "theory/closed_form/viscoelastic_restitution.hpp"
#include "theory/closed_form/viscoelastic_table.hpp"
#include "theory/cooling.hpp"
#include "theory/sonine.hpp"
#include "theory/viscoelastic.hpp"

namespace haff::theory {
namespace {

ViscoelasticModel paper_gas(double b, double H = 0.0) {
  ViscoelasticModel m;
  m.gas = Gas{3, 0.02, 1.0, 1.0};
  m.b = b;
  m.heating = H;
  return m;
}

std::vector<double> log_times(double from, double to, int per_decade) {
  std::vector<double> t{0.0};
  const int n = static_cast<int>(std::round(std::log10(to / from) * per_decade));
  for (int k = 0; k <= n; ++k) t.push_back(from * std::pow(10.0, static_cast<double>(k) / per_decade));
  return t;
}

// With a constant restitution the reduction must give the van Noije-Ernst / Brilliantov-Poeschel
// moments of sonine.cpp (linear coefficients), in 2D and 3D; 1e-12 is the quadrature's accuracy.
TEST(ViscoelasticTheory, ConstantRestitutionMomentsAreTheClosedForms) {
  for (int d : {2, 3}) {
    for (double r : {0.3, 0.8, 0.95, 1.0}) {
      const auto m = collision_moments_linear(d, [r](double) { return r; });
      const auto c = collision_moment_coefficients(d, r);
      EXPECT_NEAR(m.m2[0], c.mu2[0], 1e-12) << d << " " << r;
      EXPECT_NEAR(m.m2[1], c.mu2[1], 1e-12) << d << " " << r;
      EXPECT_NEAR(m.m4[0], c.mu4[0], 1e-12) << d << " " << r;
      EXPECT_NEAR(m.m4[1], c.mu4[1], 1e-11) << d << " " << r;
    }
  }
}

// The a2 equation's fixed points for a constant restitution: the homogeneous cooling state (H = 0)
// and the white-noise state (H/T = (omega/d) m2_0, the temperature balance at the order kept) give van Noije & Ernst's
// linear a2 (closed_form/sonine.hpp).
TEST(ViscoelasticTheory, A2EquationHasTheLinearSonineFixedPoints) {
  for (int d : {2, 3}) {
    for (double r : {0.5, 0.8, 0.95}) {
      const auto m = collision_moments_linear(d, [r](double) { return r; });
      const double omega = 1.3;
      const double hcs = closed_form::a2_linear(d, r, false);
      EXPECT_NEAR(linear_a2_rate(d, m, hcs, omega, 0.0), 0.0, 1e-12) << d << " " << r;
      const double wn = closed_form::a2_linear(d, r, true);
      const double h_over_T = omega * m.m2[0] / d;  // the balance at linear order: -2 a2 H/T is O(a2)
      EXPECT_NEAR(linear_a2_rate(d, m, wn, omega, h_over_T), 0.0, 1e-12) << d << " " << r;
      // Away from them a2 relaxes back.
      EXPECT_LT(linear_a2_rate(d, m, hcs + 0.01, omega, 0.0), 0.0);
    }
  }
}

// The Maxwellian cooling rate with the viscoelastic law equals theory/cooling.hpp's independent
// quadrature over the impact speed (gsl_integration_qagiu), at several temperatures.
TEST(ViscoelasticTheory, MaxwellianCoolingRateMatchesTheImpactSpeedQuadrature) {
  const auto model = paper_gas(0.1);
  const auto& table = closed_form::viscoelastic_restitution_table();
  for (double T : {1e-4, 0.3, 1.0, 20.0}) {
    const double zeta = cooling_rate_maxwellian(
        model.gas, [&](double u) { return table(model.b * std::pow(u, 0.2)); }, T);
    const double y[3] = {T, 0.0, 0.0};
    double rate[3];
    viscoelastic_rhs(model, y, rate);
    EXPECT_NEAR(-rate[0] / T, zeta, 1e-10 * zeta) << T;
  }
}

// Small delta: m2 = C1 2^(11/10) Gamma(21/10) delta (1 + O(delta)); the series law differs from the
// exact one at O(delta^(5/2)) in the restitution, hence by ~delta^(5/2) in m2 (coefficient ~0.5).
TEST(ViscoelasticTheory, MomentsAtSmallDelta) {
  const double lead = closed_form::viscoelastic_c1() * std::pow(2.0, 1.1) * std::tgamma(2.1);
  for (double delta : {1e-6, 1e-4}) {
    const auto m = viscoelastic_collision_moments(3, delta);
    EXPECT_NEAR(m.m2[0] / delta, lead, 5.0 * delta + 1e-6) << delta;
  }
  for (double delta : {1e-3, 1e-2}) {
    const double difference = viscoelastic_collision_moments(3, delta, ViscoelasticLaw::series).m2[0] -
                              viscoelastic_collision_moments(3, delta).m2[0];
    EXPECT_LT(std::abs(difference), 2.0 * std::pow(delta, 2.5)) << delta;
    EXPECT_GT(std::abs(difference), 0.05 * std::pow(delta, 2.5)) << delta;
  }
  // Elastic: no dissipation, and m4_1 is the elastic relaxation of a2, 2 (d - 1).
  const auto e = viscoelastic_collision_moments(3, 0.0);
  EXPECT_EQ(e.m2[0], 0.0);
  EXPECT_NEAR(e.m4[0], 0.0, 1e-14);
  EXPECT_NEAR(e.m4[1], 4.0, 1e-12);
}

// For small b the first-order law T0 (1 + t/t0)^(-5/3) holds; the relative deviation is of order
// delta (~1e-4 here; 2e-3 allows a factor 20).
TEST(ViscoelasticTheory, WeakDampingFollowsTheLeadingOrderLaw) {
  const auto model = paper_gas(1e-4);
  const double t0 = viscoelastic_leading_time_scale(model, 1.0);
  const auto ts = log_times(1e-2 * t0, 1e3 * t0, 2);
  const auto h = integrate_viscoelastic(model, 1.0, 0.0, ts);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double lead = viscoelastic_leading_temperature(model, 1.0, ts[i]);
    EXPECT_NEAR(h.T[i] / lead, 1.0, 2e-3) << ts[i];
  }
}

// Free cooling at delta(0) = 0.1: the local exponent d ln T/d ln t tends to -5/3 (Haff's law would
// give -2), approaching it as delta(T) ~ T^(1/10) -> 0; a2 first grows in magnitude on the
// collision time scale, then decays to 0 on the (much slower) cooling time scale [the two regimes
// of Brilliantov & Poeschel, PRE 61, 5573 (2000)].
TEST(ViscoelasticTheory, FreeCoolingApproachesTheFiveThirdsLaw) {
  const auto model = paper_gas(0.1);
  const auto ts = log_times(0.1, 1e9, 4);
  const auto h = integrate_viscoelastic(model, 1.0, 0.0, ts);
  EXPECT_NEAR(late_cooling_exponent(h), -5.0 / 3.0, 0.01);
  double peak = 0.0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < h.a2.size(); ++i)
    if (std::abs(h.a2[i]) > peak) peak = std::abs(h.a2[i]), at = i;
  EXPECT_GT(peak, 1e-3);
  EXPECT_GT(at, 2u);
  EXPECT_LT(at, h.a2.size() - 10);
  EXPECT_LT(std::abs(h.a2.back()), 0.25 * peak);
  for (std::size_t i = 1; i < h.T.size(); ++i) EXPECT_LT(h.T[i], h.T[i - 1]);
  // tau grows without bound but ever more slowly (tau ~ t^(1/6) late).
  EXPECT_GT(h.tau.back(), 1000.0);
}

// CVODE against an independent explicit integrator (GSL rk8pd) of the same right-hand side.
int gsl_rhs(double, const double y[], double dydt[], void* p) {
  viscoelastic_rhs(*static_cast<const ViscoelasticModel*>(p), y, dydt);
  return GSL_SUCCESS;
}

TEST(ViscoelasticTheory, CvodeAgreesWithRungeKutta) {
  for (double H : {0.0, 1e-3 / 12.0}) {
    auto model = paper_gas(0.2, H);
    const std::vector<double> ts{0.0, 1.0, 10.0, 100.0, 1000.0};
    const auto h = integrate_viscoelastic(model, 1.0, 0.05, ts);
    gsl_odeiv2_system sys{&gsl_rhs, nullptr, 3, &model};
    gsl_odeiv2_driver* drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-12);
    double y[3] = {1.0, 0.05, 0.0};
    double t = 0.0;
    for (std::size_t i = 1; i < ts.size(); ++i) {
      ASSERT_EQ(gsl_odeiv2_driver_apply(drv, &t, ts[i], y), GSL_SUCCESS);
      EXPECT_NEAR(h.T[i], y[0], 1e-7 * y[0]) << ts[i];
      EXPECT_NEAR(h.a2[i], y[1], 1e-8) << ts[i];
      EXPECT_NEAR(h.tau[i], y[2], 1e-7 * y[2]) << ts[i];
    }
    gsl_odeiv2_driver_free(drv);
  }
}

// Under white noise both rates vanish at the steady state, and the ODE started elsewhere relaxes
// to it.
TEST(ViscoelasticTheory, HeatedSteadyState) {
  const auto model = paper_gas(0.1, 1e-3 / 12.0);
  const auto s = viscoelastic_steady_state(model);
  const double y[3] = {s.T, s.a2, 0.0};
  double rate[3];
  viscoelastic_rhs(model, y, rate);
  EXPECT_LT(std::abs(rate[0]), 1e-10 * model.heating);
  EXPECT_LT(std::abs(rate[1]), 1e-10);
  EXPECT_NEAR(s.delta, viscoelastic_delta(model, s.T), 1e-15);
  const auto h = integrate_viscoelastic(model, 1.0, 0.0, std::vector<double>{0.0, 1e5});
  EXPECT_NEAR(h.T.back(), s.T, 1e-6 * s.T);
  EXPECT_NEAR(h.a2.back(), s.a2, 1e-6);
  // Stronger damping, lower steady temperature.
  EXPECT_LT(viscoelastic_steady_state(paper_gas(0.2, 1e-3 / 12.0)).T, s.T);
}

// For small b the steady state under white noise is the leading-order balance H = B Ts^(8/5) of
// dT/dt = -B T^(8/5) + H (B from the leading-order time scale, t0 = 5/(3 B T0^(3/5))), in 2-D and
// 3-D; a2 vanishes with delta. The deviations are of order delta (the next term of the restitution
// series; measured 0.95 delta for Ts and up to 0.8 delta for a2 at delta = 1e-3 and 1e-4), bounded
// by 2 delta, and they shrink with b.
TEST(ViscoelasticTheory, WeakDampingSteadyStateIsTheLeadingOrderBalance) {
  for (int d : {2, 3}) {
    SCOPED_TRACE(d);
    double previous_error = 1.0;
    for (double b : {1e-3, 1e-4}) {
      auto model = paper_gas(b, 1e-4);
      model.gas.d = d;
      const double B = 5.0 / (3.0 * viscoelastic_leading_time_scale(model, 1.0));
      const double lead = std::pow(model.heating / B, 5.0 / 8.0);
      const auto s = viscoelastic_steady_state(model);
      const double error = std::abs(s.T / lead - 1.0);
      EXPECT_LT(error, 2.0 * s.delta) << b;
      EXPECT_LT(error, previous_error) << b;
      EXPECT_LT(std::abs(s.a2), 2.0 * s.delta) << b;
      previous_error = error;
    }
  }
}

TEST(ViscoelasticTheory, RejectsBadInput) {
  EXPECT_THROW(integrate_viscoelastic(paper_gas(-1.0), 1.0, 0.0, std::vector<double>{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(integrate_viscoelastic(paper_gas(0.1), -1.0, 0.0, std::vector<double>{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(integrate_viscoelastic(paper_gas(0.1), 1.0, 0.0, std::vector<double>{2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(viscoelastic_steady_state(paper_gas(0.1)), std::invalid_argument);  // no heating
}

}  // namespace
}  // namespace haff::theory
