#include "theory/sonine.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "theory/preconditions.hpp"
#include "theory/closed_form/sonine.hpp"

namespace haff::theory {

CollisionMomentCoefficients collision_moment_coefficients(int d, double r) {
  require_dimension(d);
  require_restitution(r);
  const double dd = d;
  const double e = 1.0 - r * r;
  CollisionMomentCoefficients m{};
  // mu_2/U_d = (1 - r^2)(1 + 3a2/16 + 9a2^2/1024) for every d [the 3D form is that of
  // Brilliantov & Poeschel, Phys. Rev. E 61, 2809 (2000); re-derived here in d dimensions].
  m.mu2[0] = e;
  m.mu2[1] = 3.0 * e / 16.0;
  m.mu2[2] = 9.0 * e / 1024.0;
  // mu_4/U_d, re-derived (theory/derivations/collision_moments.py, with a Monte Carlo check);
  // the a2^0 and a2^1 terms reproduce van Noije & Ernst (1998) exactly. The a2^2 term plays
  // the role of Brilliantov & Poeschel's quadratic term (derived here, not transcribed).
  m.mu4[0] = e * (2.0 * dd + 3.0 + 2.0 * r * r) / 2.0;
  m.mu4[1] = (1.0 + r) * (62.0 * dd - 30.0 * dd * r - 30.0 * r * r * r + 30.0 * r * r - 117.0 * r + 85.0) / 32.0;
  m.mu4[2] = (1.0 + r) * (30.0 * dd * r + 34.0 * dd + 30.0 * r * r * r - 30.0 * r * r - 99.0 * r + 35.0) / 2048.0;
  return m;
}

double a2_linear(int d, double r, SonineState state) {
  require_dimension(d);
  require_restitution(r);
  return closed_form::a2_linear(d, r, state == SonineState::white_noise);
}

namespace {
// Coefficients q0 + q1 a2 + q2 a2^2 of the stationary fourth-moment balance mu_4 - (d+2) X = 0
// with X = (1 + a2) mu_2 (HCS, truncated at a2^2) or X = mu_2 (white noise).
void balance_quadratic(int d, double r, SonineState state, double q[3]) {
  const auto m = collision_moment_coefficients(d, r);
  const double k = d + 2.0;
  if (state == SonineState::homogeneous_cooling) {
    q[0] = m.mu4[0] - k * m.mu2[0];
    q[1] = m.mu4[1] - k * (m.mu2[0] + m.mu2[1]);
    q[2] = m.mu4[2] - k * (m.mu2[1] + m.mu2[2]);
  } else {
    for (int i = 0; i < 3; ++i) q[i] = m.mu4[i] - k * m.mu2[i];
  }
}
}  // namespace

double a2_balance_residual(int d, double r, double a2, SonineState state) {
  double q[3];
  balance_quadratic(d, r, state, q);
  return q[0] + a2 * (q[1] + a2 * q[2]);
}

double a2_nonlinear(int d, double r, SonineState state) {
  double q[3];
  balance_quadratic(d, r, state, q);
  const double linear = a2_linear(d, r, state);
  if (q[0] == 0.0) return 0.0;  // r = 1: the Maxwellian is exact
  const double disc = q[1] * q[1] - 4.0 * q[2] * q[0];
  if (disc < 0.0)
    throw std::domain_error(fmt::format("no real a2 for d = {}, r = {}: the Sonine balance has no root", d, r));
  // Numerically stable roots: t = -(q1 + sign(q1) sqrt(disc))/2, roots t/q2 and q0/t.
  const double t = -0.5 * (q[1] + std::copysign(std::sqrt(disc), q[1]));
  const double root_small = q[0] / t;
  if (q[2] == 0.0) return root_small;
  const double root_large = t / q[2];
  return std::abs(root_small - linear) <= std::abs(root_large - linear) ? root_small : root_large;
}

double a2_coefficient(int d, double r, SonineState state, SonineApproximation approximation) {
  switch (approximation) {
    case SonineApproximation::maxwellian:
      require_dimension(d);
      require_restitution(r);
      return 0.0;
    case SonineApproximation::linear:
      return a2_linear(d, r, state);
    case SonineApproximation::nonlinear:
      return a2_nonlinear(d, r, state);
  }
  throw std::invalid_argument("unknown Sonine approximation");
}

double cooling_sonine_factor(double a2, SonineApproximation approximation) {
  switch (approximation) {
    case SonineApproximation::maxwellian:
      return 1.0;
    case SonineApproximation::linear:
      return 1.0 + 3.0 * a2 / 16.0;
    case SonineApproximation::nonlinear:
      return (1.0 + 3.0 * a2 / 32.0) * (1.0 + 3.0 * a2 / 32.0);
  }
  throw std::invalid_argument("unknown Sonine approximation");
}

double collision_sonine_factor(double a2, SonineApproximation approximation) {
  switch (approximation) {
    case SonineApproximation::maxwellian:
      return 1.0;
    case SonineApproximation::linear:
      return 1.0 - a2 / 16.0;
    case SonineApproximation::nonlinear:
      return (1.0 + 3.0 * a2 / 32.0) * (1.0 - 5.0 * a2 / 32.0);
  }
  throw std::invalid_argument("unknown Sonine approximation");
}

double mean_speed_sonine_factor(double a2) {
  return 1.0 - a2 / 8.0;
}

}  // namespace haff::theory
