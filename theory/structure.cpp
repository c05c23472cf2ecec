#include "theory/structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "theory/collision_frequency.hpp"
#include "theory/cooling.hpp"
#include "theory/preconditions.hpp"
#include "theory/stability.hpp"
#include "theory/steady_state.hpp"
#include "theory/transport.hpp"

namespace haff::theory {

namespace {

// p / (n T) of the gas at packing fraction phi, and S0 = 1 / (d(n Z)/dn) by a central difference.
double compressibility_S0(int d, double phi, double r) {
  const double h = 1e-6 * std::max(phi, 1e-3);
  auto nZ = [&](double p) { return p * compressibility_factor(d, p, r); };
  const double lo = std::max(phi - h, 0.0);
  return (phi + h - lo) / (nZ(phi + h) - nZ(lo));
}

}  // namespace

HeatedHydrodynamics heated_hydrodynamics(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                                         SonineApproximation approximation) {
  validate(gas);
  require_restitution(r);
  HeatedHydrodynamics h;
  const int d = gas.d;
  const double dd = d;
  const double phi = packing_fraction(gas);
  h.chi = contact_value(gas);
  h.chi_log_derivative = contact_value_log_derivative(d, phi);
  h.a2 = r < 1.0 ? a2_coefficient(d, r, SonineState::white_noise, approximation) : 0.0;
  h.T = r < 1.0 ? steady_state(gas, r, heating, approximation).Ts : 1.0;
  const DiluteTransport tr = dilute_transport_with_a2(d, r, h.a2);
  const double eta = elastic_shear_viscosity(gas, h.T) / (h.chi * tr.nu_eta_star);
  const double kappa =
      elastic_thermal_conductivity(gas, h.T) * (dd - 1.0) / dd * (1.0 + 2.0 * h.a2) / (h.chi * tr.nu_kappa_star);
  h.nu = eta / (gas.mass * gas.n);
  h.nu_longitudinal = 2.0 * (dd - 1.0) / dd * h.nu;
  h.thermal_diffusivity = 2.0 * kappa / (dd * gas.n);
  h.zeta = r < 1.0 ? cooling_rate(gas, r, h.T, h.a2, approximation) : 0.0;
  h.omega = collision_frequency(gas, h.T, h.a2, approximation);
  h.Z = compressibility_factor(d, phi, r);
  h.S0 = compressibility_S0(d, phi, r);
  h.xi_perp = h.zeta > 0.0 ? std::sqrt(2.0 * h.nu / h.zeta) : std::numeric_limits<double>::infinity();
  return h;
}

double equilibrium_structure_factor(const Gas& gas, double k) {
  validate(gas);
  require_non_negative("wave number k", k);
  const double x = k * gas.sigma;
  const double phi = packing_fraction(gas);
  if (gas.d == 3) {
    // n (4 pi sigma^3 / 3) 3 (sin x - x cos x) / x^3, with 8 phi = n 4 pi sigma^3 / 3.
    const double shape = x < 1e-3 ? 1.0 - x * x / 10.0 : 3.0 * (std::sin(x) - x * std::cos(x)) / (x * x * x);
    return 1.0 - 8.0 * phi * shape;
  }
  // 2D: n pi sigma^2 2 J1(x)/x with 4 phi = n pi sigma^2.
  const double shape = x < 1e-3 ? 1.0 - x * x / 8.0 : 2.0 * std::cyl_bessel_j(1.0, x) / x;
  return 1.0 - 4.0 * phi * shape;
}

namespace {

// Stationary <R^2> and <P^2> of the longitudinal block at wave number q.
std::pair<double, double> longitudinal_variances(const HeatedHydrodynamics& h, int d, double mass, double q) {
  const double dd = d;
  const double v0 = std::sqrt(h.T / mass);
  Eigen::Matrix3d M;
  M(0, 0) = 0.0;
  M(0, 1) = 0.0;
  M(0, 2) = -q * v0;
  M(1, 0) = -h.zeta * (1.0 + h.chi_log_derivative);
  M(1, 1) = -h.thermal_diffusivity * q * q - 1.5 * h.zeta;
  M(1, 2) = -2.0 * h.Z / dd * q * v0;
  M(2, 0) = q * v0 / h.S0;
  M(2, 1) = q * v0 * h.Z;
  M(2, 2) = -h.nu_longitudinal * q * q;
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  B(1, 1) = 2.0 * h.thermal_diffusivity * q * q * (2.0 / dd) + 4.0 / dd * h.zeta;  // internal + the kicks' energy
  B(2, 2) = 2.0 * h.nu_longitudinal * q * q + h.zeta;                              // internal + the kicks' momentum
  // The Lyapunov equation M C + C M^T = -B as a 9 x 9 linear system in vec C.
  Eigen::Matrix<double, 9, 9> K = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l < 3; ++l) {
        K(3 * i + j, 3 * l + j) += M(i, l);  // (M C)_ij
        K(3 * i + j, 3 * i + l) += M(j, l);  // (C M^T)_ij
      }
      b(3 * i + j) = -B(i, j);
    }
  const Eigen::Matrix<double, 9, 1> c = K.fullPivLu().solve(b);
  return {c(0), c(8)};
}

}  // namespace

HeatedStructure heated_structure(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                                 const std::vector<double>& k, SonineApproximation approximation) {
  HeatedStructure s;
  s.hydro = heated_hydrodynamics(gas, r, heating, approximation);
  const HeatedHydrodynamics& h = s.hydro;
  s.k = k;
  for (double q : k) {
    require_positive("wave number k", q);
    // Transverse: dX = -nu k^2 X dt + noise of rate 2 nu k^2 (internal) + zeta (the kicks, H / T).
    s.S_perp.push_back(1.0 + h.zeta / (2.0 * h.nu * q * q));
    const auto [rho, par] = longitudinal_variances(h, gas.d, gas.mass, q);
    const double S_eq = equilibrium_structure_factor(gas, q);
    s.S_equilibrium.push_back(S_eq);
    s.S.push_back(S_eq + rho - h.S0);
    s.S_par.push_back(par);
    s.shear_rate_t.push_back(h.nu * q * q);
    s.shear_rate_tau.push_back(h.nu * q * q / h.omega);
  }
  s.xi_perp = h.xi_perp;
  s.xi_par = std::numeric_limits<double>::infinity();
  if (h.zeta > 0.0) {
    // 1/xi_par^2 = lim k^2 (S_par - 1), taken far below every hydrodynamic scale.
    const double q = 1e-3 / h.xi_perp;
    const double excess = q * q * (longitudinal_variances(h, gas.d, gas.mass, q).second - 1.0);
    s.xi_par = excess > 0.0 ? 1.0 / std::sqrt(excess) : std::numeric_limits<double>::infinity();
    if (gas.d == 3) {
      const double inv_perp = 1.0 / (s.xi_perp * s.xi_perp), inv_par = excess > 0.0 ? excess : 0.0;
      s.tail_par = inv_perp / (4.0 * std::numbers::pi * gas.n);
      s.tail_perp = (inv_perp + inv_par) / (8.0 * std::numbers::pi * gas.n);
    }
  }
  return s;
}

std::vector<double> box_wave_numbers(int d, double L, int n2_max, int extra, double k_max) {
  require_dimension(d);
  require_positive("box edge L", L);
  std::vector<double> k;
  const int reach = static_cast<int>(std::floor(std::sqrt(static_cast<double>(n2_max))));
  std::vector<bool> present(static_cast<std::size_t>(n2_max) + 1, false);
  for (int a = 0; a <= reach; ++a)
    for (int b = 0; b <= reach; ++b)
      for (int c = 0; c <= (d == 3 ? reach : 0); ++c) {
        const int m = a * a + b * b + c * c;
        if (m > 0 && m <= n2_max) present[static_cast<std::size_t>(m)] = true;
      }
  const double unit = 2.0 * std::numbers::pi / L;
  for (int m = 1; m <= n2_max; ++m)
    if (present[static_cast<std::size_t>(m)]) k.push_back(unit * std::sqrt(static_cast<double>(m)));
  const double top = k.empty() ? unit : k.back();
  if (extra > 0 && k_max > top)
    for (int j = 1; j <= extra; ++j) k.push_back(top * std::pow(k_max / top, static_cast<double>(j) / extra));
  return k;
}

double cooling_transverse_rate(const Gas& gas, double r, double k, SonineApproximation approximation) {
  require_positive("wave number k", k);
  const HcsStability st = hcs_stability(gas, r, approximation);
  const HydrodynamicModes modes = hcs_modes(gas.d, st.transport, k * st.length_unit);
  return 2.0 * modes.shear / st.collisions_per_unit_s;
}

std::vector<double> cooling_transverse_structure(const Gas& gas, double r, double k, const std::vector<double>& tau,
                                                 SonineApproximation approximation) {
  const HcsStability st = hcs_stability(gas, r, approximation);
  const double ks = k * st.length_unit;
  const double diffusion = st.transport.eta_star * ks * ks;  // eta* k*^2, the internal noise's rate
  const double rate = cooling_transverse_rate(gas, r, k, approximation);
  // dX/dtau = rate X + diffusion / c; X(0) = 1.
  const double source = diffusion / st.collisions_per_unit_s;
  std::vector<double> X;
  for (double t : tau) {
    require_non_negative("tau", t);
    if (std::abs(rate) < 1e-14)
      X.push_back(1.0 + source * t);
    else {
      const double fixed = -source / rate;
      X.push_back(fixed + (1.0 - fixed) * std::exp(rate * t));
    }
  }
  return X;
}

}  // namespace haff::theory
