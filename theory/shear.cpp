#include "theory/shear.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "theory/preconditions.hpp"
#include "theory/transport.hpp"

namespace haff::theory {

ShearModel parse_shear_model(std::string_view name, std::string_view option) {
  if (name == "grad") return ShearModel::grad;
  if (name == "grad-nonlinear") return ShearModel::grad_nonlinear;
  if (name == "bgk") return ShearModel::bgk;
  throw std::invalid_argument(fmt::format("{} {} is not one of grad, grad-nonlinear, bgk", option, name));
}

std::string shear_model_name(ShearModel model) {
  switch (model) {
    case ShearModel::grad:
      return "grad";
    case ShearModel::grad_nonlinear:
      return "grad-nonlinear";
    case ShearModel::bgk:
      return "bgk";
  }
  return "grad";
}

ShearDensityModel parse_shear_density_model(std::string_view name, std::string_view option) {
  if (name == "enskog") return ShearDensityModel::enskog;
  if (name == "chi") return ShearDensityModel::chi;
  if (name == "boltzmann") return ShearDensityModel::boltzmann;
  throw std::invalid_argument(fmt::format("{} {} is not one of enskog, chi, boltzmann", option, name));
}

std::string shear_density_model_name(ShearDensityModel model) {
  switch (model) {
    case ShearDensityModel::enskog:
      return "enskog";
    case ShearDensityModel::chi:
      return "chi";
    case ShearDensityModel::boltzmann:
      return "boltzmann";
  }
  return "enskog";
}

ShearCollisionIntegrals shear_collision_integrals(int d, double r, ShearModel model) {
  require_dimension(d);
  require_restitution(r);
  const double dd = d;
  ShearCollisionIntegrals c;
  c.beta = (1.0 + r) * (2.0 * dd + 3.0 - 3.0 * r) / (4.0 * dd);
  c.zeta_star = (dd + 2.0) * (1.0 - r * r) / (4.0 * dd);
  c.bgk_rate = c.beta - c.zeta_star;  // = (1 + r)[(d + 1) + (d - 1) r]/(4d)
  if (model == ShearModel::grad_nonlinear) {
    // Exact collisional moment of Grad's f (theory/derivations/shear_moments.py). In 2D
    // Pi*.Pi* = (Pi*:Pi*) I/2 for a traceless Pi*, so one isotropic coefficient carries both.
    if (d == 3) {
      c.lambda1 = -(1.0 + r) * (3.0 - r) / 56.0;
      c.lambda2 = (1.0 + r) * (3.0 * r + 5.0) / 672.0;
    } else {
      c.lambda1 = 0.0;
      c.lambda2 = -3.0 * (1.0 - r * r) / 128.0;
    }
  }
  return c;
}

ShearEnskogTerms shear_enskog_terms(int d, double phi, double r, ShearDensityModel density) {
  require_dimension(d);
  require_restitution(r);
  ShearEnskogTerms e;
  e.phi = phi;
  e.chi = phi > 0.0 ? contact_value(d, phi) : 1.0;
  if (density == ShearDensityModel::boltzmann) e.chi = 1.0;
  if (density != ShearDensityModel::enskog) return e;  // the rate factor only: no pair displacement
  const double dd = d;
  const double two = std::pow(2.0, d - 2);
  e.kappa = two * (1.0 + r) * (3.0 * r - 1.0) * phi * e.chi / (dd + 2.0);
  e.transfer = two * (1.0 + r) * phi * e.chi;
  e.transfer_shear =
      std::pow(2.0, 2 * d + 1) * dd * (1.0 + r) * phi * phi * e.chi / (std::numbers::pi * (dd + 2.0) * (dd + 2.0));
  return e;
}

namespace {

// Kinetic Pi* (traceless; USF symmetry: xx, yy, zz, xy) and a*.
struct Unknowns {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, a = 0.0;
};

// Lambda*_ij = Lambda_ij/(n T nu_0) of the level at the given state (kinetic Pi*, a*).
std::array<double, 4> collisional_moment(int d, const ShearCollisionIntegrals& c, const ShearEnskogTerms& e,
                                         const Unknowns& u) {
  const double chi = e.chi;
  const double Q = u.xx * u.xx + u.yy * u.yy + (d == 3 ? u.zz * u.zz : 0.0) + 2.0 * u.xy * u.xy;
  const double pc_xy = 2.0 * e.transfer / (d + 2.0) * u.xy - e.transfer_shear * u.a;
  const double trace_work = -2.0 / d * u.a * pc_xy;  // the collisional stress's work, shared evenly
  const double iso = chi * (-c.zeta_star + c.lambda2 * Q) + trace_work;
  // (Pi.Pi)_xx = Pi_xx^2 + Pi_xy^2, (Pi.Pi)_yy = Pi_yy^2 + Pi_xy^2, (Pi.Pi)_xy = Pi_xy (Pi_xx + Pi_yy)
  return {chi * (-c.beta * u.xx + c.lambda1 * (u.xx * u.xx + u.xy * u.xy)) + iso,
          chi * (-c.beta * u.yy + c.lambda1 * (u.yy * u.yy + u.xy * u.xy)) + iso,
          chi * (-c.beta * u.zz + c.lambda1 * u.zz * u.zz) + iso,
          chi * (-c.beta * u.xy + c.lambda1 * u.xy * (u.xx + u.yy)) - e.kappa * u.a};
}

// Steady moment equations a*(delta_ix P_yj + delta_jx P_yi) - Lambda*_ij, kinetic P = I + Pi*.
std::array<double, 4> balance(int d, const ShearCollisionIntegrals& c, const ShearEnskogTerms& e, const Unknowns& u) {
  const auto L = collisional_moment(d, c, e, u);
  return {2.0 * u.a * u.xy - L[0], -L[1], -L[2], u.a * (1.0 + u.yy) - L[3]};
}

// The linear closure in closed form: with u = a*^2, c1 = 2 transfer/(d+2), c2 = transfer_shear,
//   (2 c2/(d chi beta)) u^2 + [(1 + c1)(1 + kappa) - zeta*/beta + c2 chi beta] u
//       - (d/2) chi^2 beta zeta* = 0,
//   Pi*_yy = [-zeta* + 2 c2 u/(d chi)] / (beta (1 + c1)),  Pi*_xy = -a* (1 + kappa + Pi*_yy)/(chi beta)
// (docs/theory.md, section 15); dilute: a*^2 = d beta^2 zeta*/(2(beta - zeta*)), Pi*_yy = -zeta*/beta.
Unknowns linear_solution(int d, const ShearCollisionIntegrals& c, const ShearEnskogTerms& e) {
  const double dd = d, chi = e.chi, beta = c.beta, zeta = c.zeta_star;
  const double c1 = 2.0 * e.transfer / (dd + 2.0), c2 = e.transfer_shear;
  const double A = 2.0 * c2 / (dd * chi * beta);
  const double B = (1.0 + c1) * (1.0 + e.kappa) - zeta / beta + c2 * chi * beta;
  const double C = 0.5 * dd * chi * chi * beta * zeta;
  const double usq = C > 0.0 ? 2.0 * C / (B + std::sqrt(B * B + 4.0 * A * C)) : 0.0;
  Unknowns u;
  u.a = std::sqrt(usq);
  u.yy = (-zeta + 2.0 * c2 * usq / (dd * chi)) / (beta * (1.0 + c1));
  u.zz = d == 3 ? u.yy : 0.0;
  u.xx = -(dd - 1.0) * u.yy;
  u.xy = u.a > 0.0 ? -u.a * (1.0 + e.kappa + u.yy) / (chi * beta) : 0.0;  // no -0 at r = 1
  return u;
}

// Newton iteration on the full (quadratic) balance from the linear solution; the Jacobian by
// central differences (the residual is a quadratic polynomial, so these are exact to round-off).
Unknowns newton_solution(int d, const ShearCollisionIntegrals& c, const ShearEnskogTerms& e, int& iterations) {
  Unknowns u = linear_solution(d, c, e);
  const int n = d == 3 ? 4 : 3;
  auto pack = [d](const Unknowns& v) {
    Eigen::VectorXd x(d == 3 ? 4 : 3);
    if (d == 3)
      x << v.xx, v.yy, v.xy, v.a;
    else
      x << v.xx, v.xy, v.a;
    return x;
  };
  auto unpack = [d](const Eigen::VectorXd& x) {
    Unknowns v;
    if (d == 3) {
      v.xx = x[0], v.yy = x[1], v.xy = x[2], v.a = x[3];
      v.zz = -v.xx - v.yy;
    } else {
      v.xx = x[0], v.xy = x[1], v.a = x[2];
      v.yy = -v.xx;
    }
    return v;
  };
  auto residual = [&](const Eigen::VectorXd& x) {
    const auto R = balance(d, c, e, unpack(x));
    Eigen::VectorXd out(n);
    if (d == 3)
      out << R[0], R[1], R[2], R[3];
    else
      out << R[0], R[1], R[3];
    return out;
  };
  Eigen::VectorXd x = pack(u);
  iterations = 0;
  for (; iterations < 50; ++iterations) {
    const Eigen::VectorXd R = residual(x);
    if (R.cwiseAbs().maxCoeff() < 1e-15) break;
    Eigen::MatrixXd J(n, n);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      J.col(k) = (residual(xp) - residual(xm)) / (2.0 * h);
    }
    const Eigen::VectorXd step = J.partialPivLu().solve(R);
    x -= step;
    if (step.cwiseAbs().maxCoeff() < 1e-15) {
      ++iterations;
      break;
    }
  }
  if (!(residual(x).cwiseAbs().maxCoeff() < 1e-12) || !(x[n - 1] >= 0.0))
    throw std::runtime_error("uniform shear flow: the grad-nonlinear balance did not converge");
  return unpack(x);
}

// Fourth cumulant of the BGK model's steady USF distribution. Its moments
// M_pqs = <V_x^p V_y^q V_z^s> (units T = m = 1, rates in nu_0) obey, at degree k,
//   (nu' + k zeta/2) M_pqs + a* p M_(p-1)(q+1)s = nu' M^Maxwell_pqs,
// triangular in p: the x-power is traded for a y-power by the shear [Garzo & Santos 2003].
double bgk_fourth_cumulant(int d, double rate, double zeta, double a) {
  // m[p][q][s] for p + q + s = 2 and 4.
  auto maxwell = [](int p, int q, int s) {
    auto dfact = [](int k) { return k == 0 ? 1.0 : (k == 2 ? 1.0 : (k == 4 ? 3.0 : 0.0)); };
    if (p % 2 || q % 2 || s % 2) return 0.0;
    return dfact(p) * dfact(q) * dfact(s);
  };
  double M[5][5][5] = {};
  for (int k : {2, 4}) {
    for (int s = 0; s <= (d == 3 ? k : 0); ++s)
      for (int p = 0; p <= k - s; ++p) {  // increasing p: M_(p-1)(q+1)s is known
        const int q = k - s - p;
        const double shear = p > 0 ? a * p * M[p - 1][q + 1][s] : 0.0;
        M[p][q][s] = (rate * maxwell(p, q, s) - shear) / (rate + 0.5 * k * zeta);
      }
  }
  const double V2 = M[2][0][0] + M[0][2][0] + (d == 3 ? M[0][0][2] : 0.0);
  double V4 = M[4][0][0] + M[0][4][0] + 2.0 * M[2][2][0];
  if (d == 3) V4 += M[0][0][4] + 2.0 * (M[2][0][2] + M[0][2][2]);
  return d * V4 / ((d + 2.0) * V2 * V2) - 1.0;
}

}  // namespace

ShearState uniform_shear_state(int d, double r, double phi, ShearModel model, ShearDensityModel density) {
  require_dimension(d);
  require_restitution(r);
  require_non_negative("packing fraction phi", phi);
  ShearState s;
  s.d = d;
  s.r = r;
  s.model = model;
  s.density = density;
  s.integrals = shear_collision_integrals(d, r, model);
  s.enskog = shear_enskog_terms(d, phi, r, density);
  s.phi = phi;
  s.chi = s.enskog.chi;
  const auto& c = s.integrals;
  const auto& e = s.enskog;
  const Unknowns u =
      model == ShearModel::grad_nonlinear ? newton_solution(d, c, e, s.iterations) : linear_solution(d, c, e);
  s.a_star = u.a;
  s.Pk_xx = 1.0 + u.xx;
  s.Pk_yy = 1.0 + u.yy;
  s.Pk_zz = d == 3 ? 1.0 + u.zz : std::numeric_limits<double>::quiet_NaN();
  s.Pk_xy = u.xy;
  const double c1 = 2.0 * e.transfer / (d + 2.0);
  s.P_xx = s.Pk_xx + e.transfer + c1 * u.xx;
  s.P_yy = s.Pk_yy + e.transfer + c1 * u.yy;
  s.P_zz = d == 3 ? s.Pk_zz + e.transfer + c1 * u.zz : std::numeric_limits<double>::quiet_NaN();
  s.P_xy = s.Pk_xy + c1 * u.xy - e.transfer_shear * u.a;
  // eta* = -P*_xy/a*; at a* = 0 (r = 1) its limit, the Navier-Stokes value of the closed form.
  if (s.a_star > 0.0)
    s.eta_star = -s.P_xy / s.a_star;
  else
    s.eta_star = (1.0 + e.kappa + u.yy) * (1.0 + c1) / (e.chi * c.beta) + e.transfer_shear;
  const double Q = u.xx * u.xx + u.yy * u.yy + (d == 3 ? u.zz * u.zz : 0.0) + 2.0 * u.xy * u.xy;
  s.zeta_star = e.chi * (c.zeta_star - (c.lambda1 + d * c.lambda2) * Q / d);
  s.a2 = model == ShearModel::bgk ? bgk_fourth_cumulant(d, e.chi * c.bgk_rate, e.chi * c.zeta_star, s.a_star) : 0.0;
  return s;
}

ShearState uniform_shear_state(const Gas& gas, double r, ShearModel model, ShearDensityModel density) {
  validate(gas);
  return uniform_shear_state(gas.d, r, packing_fraction(gas), model, density);
}

std::optional<double> steady_shear_temperature(const Gas& gas, const ShearState& state, double a) {
  require_positive("shear rate a", a);
  if (!(state.a_star > 0.0)) return std::nullopt;
  const double nu1 = reference_collision_frequency(gas, 1.0);  // nu_0 at T = 1, proportional to sqrt(T)
  const double sqrtT = a / (state.a_star * nu1);
  return sqrtT * sqrtT;
}

double shear_viscosity_navier_stokes(int d, double r, double phi, bool second_sonine, ShearDensityModel density) {
  const auto c = shear_collision_integrals(d, r, ShearModel::grad);
  const auto e = shear_enskog_terms(d, phi, r, density);
  const double kinetic =
      (1.0 + e.kappa) / (e.chi * c.beta) * (second_sonine ? elastic_viscosity_second_sonine_factor(d) : 1.0);
  return kinetic * (1.0 + 2.0 * e.transfer / (d + 2.0)) + e.transfer_shear;
}

ViscousHeating viscous_heating(const Gas& gas, double r, double a, double T, ShearDensityModel density) {
  validate(gas);
  require_restitution(r);
  require_non_negative("shear rate a", a);
  require_positive("temperature T", T);
  const double phi = packing_fraction(gas);
  const double eta0 = elastic_shear_viscosity(gas, T);
  ViscousHeating h;
  h.eta = eta0 * shear_viscosity_navier_stokes(gas.d, r, phi, false, density);
  h.eta_second_sonine = eta0 * shear_viscosity_navier_stokes(gas.d, r, phi, true, density);
  const double factor = 2.0 / (gas.d * gas.n) * a * a;
  h.heating = factor * h.eta;
  h.heating_second_sonine = factor * h.eta_second_sonine;
  const auto e = shear_enskog_terms(gas.d, phi, r, density);
  h.cooling = e.chi * shear_collision_integrals(gas.d, r, ShearModel::grad).zeta_star *
              reference_collision_frequency(gas, T) * T;
  h.dT_dt = h.heating - h.cooling;
  h.dT_dt_second_sonine = h.heating_second_sonine - h.cooling;
  return h;
}

}  // namespace haff::theory
