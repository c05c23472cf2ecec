#pragma once
// The coefficient of normal restitution of viscoelastic spheres, header-only and standard library
// only (see statics.hpp for why): the engine's rule md/rules/viscoelastic.hpp evaluates it in every
// collision, theory/viscoelastic.hpp integrates the kinetic theory built on it.
//
// Contact model [Brilliantov, Spahn, Hertzsch & Poeschel, PRE 53, 5382 (1996)]: the compression
// xi of two spheres obeys m_eff xi'' = -rho (xi^(3/2) + (3/2) A sqrt(xi) xi'), rho = 2 Y sqrt(R_eff)
// / (3 (1 - nu^2)), with xi(0) = 0 and xi'(0) = v_n, the normal impact speed. In units of the
// elastic length (v_n^2 m_eff/rho)^(2/5) and time (v_n^2 m_eff/rho)^(2/5)/v_n it becomes
//
//   x'' = -sqrt(x) (x + gamma x'),   x(0) = 0, x'(0) = 1,   gamma = b v_n^(1/5),
//
// with the one material constant b = A kappa^(2/5), kappa = (3/2)^(3/2) Y sqrt(R_eff) / (m_eff
// (1 - nu^2)) = (3/2)^(5/2) rho/m_eff, so that r depends on v_n only through gamma. The contact
// ends when the force vanishes, x + gamma x' = 0 (it would turn attractive afterwards), and r =
// -x' there [Schwager & Poeschel, PRE 78, 051304 (2008)]; the collision of the older papers that
// ended at x = 0 differs from this one at order gamma^(5/2).
//
// Series [Schwager & Poeschel, PRE 57, 650 (1998); Ramirez, Poeschel, Brilliantov & Schwager,
// PRE 60, 4465 (1999)]: r = 1 - C1 gamma + C2 gamma^2 + O(gamma^(5/2)), with
// C1 = Gamma(3/5) sqrt(pi) / (2^(1/5) 5^(2/5) Gamma(21/10)) = 1.15344 and C2 = (3/5) C1^2 = 0.79826.
// viscoelastic_restitution_exact() integrates the contact ODE (Dormand-Prince 5(4), adaptive
// steps, the force-free instant located by regula falsi on the last step); the table of
// viscoelastic_table.hpp interpolates it for the engine.

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <stdexcept>

namespace haff::theory::closed_form {

// C1 of the series, 1.153440...
inline double viscoelastic_c1() {
  return std::tgamma(0.6) * std::sqrt(std::numbers::pi) / (std::pow(2.0, 0.2) * std::pow(5.0, 0.4) * std::tgamma(2.1));
}

// C2 = (3/5) C1^2, 0.798262...
inline double viscoelastic_c2() {
  const double c1 = viscoelastic_c1();
  return 0.6 * c1 * c1;
}

// The dimensionless damping gamma = b v_n^(1/5) of an impact at normal speed v_n >= 0.
inline double viscoelastic_gamma(double b, double normal_speed) {
  return b * std::pow(normal_speed, 0.2);
}

// The series to second order in gamma; its error is O(gamma^(5/2)).
inline double viscoelastic_restitution_series(double gamma) {
  return 1.0 - viscoelastic_c1() * gamma + viscoelastic_c2() * gamma * gamma;
}

namespace viscoelastic_detail {

struct ContactState {
  double x = 0.0;  // compression in elastic units
  double v = 1.0;  // compression rate
};

inline ContactState contact_rate(double gamma, const ContactState& y) {
  const double x = std::max(y.x, 0.0);
  return {y.v, -std::sqrt(x) * (x + gamma * y.v)};
}

// One Dormand-Prince step of size h: the fifth-order state and the difference to the embedded
// fourth-order one (the error estimate).
inline ContactState dormand_prince_step(double gamma, const ContactState& y, double h, ContactState& error) {
  auto at = [&](std::initializer_list<double> a, const std::array<ContactState, 7>& k) {
    ContactState s = y;
    std::size_t i = 0;
    for (double c : a) {
      s.x += h * c * k[i].x;
      s.v += h * c * k[i].v;
      ++i;
    }
    return s;
  };
  std::array<ContactState, 7> k{};
  k[0] = contact_rate(gamma, y);
  k[1] = contact_rate(gamma, at({1.0 / 5}, k));
  k[2] = contact_rate(gamma, at({3.0 / 40, 9.0 / 40}, k));
  k[3] = contact_rate(gamma, at({44.0 / 45, -56.0 / 15, 32.0 / 9}, k));
  k[4] = contact_rate(gamma, at({19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729}, k));
  k[5] = contact_rate(gamma, at({9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}, k));
  const ContactState next = at({35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}, k);
  k[6] = contact_rate(gamma, next);
  // b5 - b4 of the embedded pair.
  constexpr std::array<double, 7> e{35.0 / 384 - 5179.0 / 57600,
                                    0.0,
                                    500.0 / 1113 - 7571.0 / 16695,
                                    125.0 / 192 - 393.0 / 640,
                                    -2187.0 / 6784 + 92097.0 / 339200,
                                    11.0 / 84 - 187.0 / 2100,
                                    -1.0 / 40};
  error = {0.0, 0.0};
  for (std::size_t i = 0; i < 7; ++i) {
    error.x += h * e[i] * k[i].x;
    error.v += h * e[i] * k[i].v;
  }
  return next;
}

inline double force_sign(double gamma, const ContactState& y) {
  return y.x + gamma * y.v;
}

}  // namespace viscoelastic_detail

// r(gamma) from the contact ODE, to a relative accuracy of about `tolerance` (per-step error
// control; tests compare tolerances). gamma >= 0; gamma = 0 is elastic. Costs a few hundred steps
// for gamma <= 1 and grows with gamma (the slow, overdamped return), hence the upper limit.
inline double viscoelastic_restitution_exact(double gamma, double tolerance = 1e-13) {
  using namespace viscoelastic_detail;
  if (!(gamma >= 0.0) || gamma > 1e3)
    throw std::invalid_argument("viscoelastic_restitution_exact: gamma must lie in [0, 1000]");
  if (gamma == 0.0) return 1.0;
  // Start just after first contact from the series x = s - (4/15) gamma s^(5/2) - (4/35) s^(7/2),
  // x' = 1 - (2/3) gamma s^(3/2) - (2/5) s^(5/2) (error O(gamma^2 s^4)): the right-hand side has
  // a square-root singularity at x = 0 that would otherwise cost many tiny steps.
  const double s0 = std::min(1e-4, std::pow(1e-6 / gamma, 2.0 / 3.0));
  ContactState y{s0 - (4.0 / 15) * gamma * std::pow(s0, 2.5) - (4.0 / 35) * std::pow(s0, 3.5),
                 1.0 - (2.0 / 3) * gamma * std::pow(s0, 1.5) - 0.4 * std::pow(s0, 2.5)};
  double h = 1e-3;
  for (long steps = 0; steps < 10'000'000; ++steps) {
    ContactState err;
    const ContactState next = dormand_prince_step(gamma, y, h, err);
    const double scale = std::max(std::abs(err.x) / (tolerance * (1.0 + std::abs(next.x))),
                                  std::abs(err.v) / (tolerance * (1.0 + std::abs(next.v))));
    if (scale > 1.0) {
      h *= std::max(0.2, 0.9 * std::pow(scale, -0.2));
      continue;
    }
    if (force_sign(gamma, next) <= 0.0 && next.v < 0.0) {
      // The force vanishes within this step: regula falsi (Illinois) on the step size.
      double lo = 0.0, hi = h;
      double f_lo = force_sign(gamma, y), f_hi = force_sign(gamma, next);
      ContactState at_root = next;
      int side = 0;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * h; ++it) {
        const double mid = std::clamp((lo * f_hi - hi * f_lo) / (f_hi - f_lo), lo, hi);
        ContactState unused;
        at_root = dormand_prince_step(gamma, y, mid, unused);
        const double f = force_sign(gamma, at_root);
        if (f == 0.0) break;
        if (f > 0.0) {
          lo = mid;
          f_lo = f;
          if (side == +1) f_hi *= 0.5;
          side = +1;
        } else {
          hi = mid;
          f_hi = f;
          if (side == -1) f_lo *= 0.5;
          side = -1;
        }
      }
      return -at_root.v;
    }
    y = next;
    h *= std::min(5.0, 0.9 * std::pow(std::max(scale, 1e-10), -0.2));
  }
  throw std::runtime_error("viscoelastic_restitution_exact: no end of contact after 10^7 steps");
}

}  // namespace haff::theory::closed_form
