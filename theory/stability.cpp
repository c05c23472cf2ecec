#include "theory/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "theory/preconditions.hpp"

namespace haff::theory {

std::vector<double> hcs_mode_matrix(int d, const DiluteTransport& tr, double k) {
  require_dimension(d);
  require_non_negative("scaled wave number k*", k);
  const int n = d + 2;
  const double dd = d;
  std::vector<double> m(static_cast<std::size_t>(n * n), 0.0);
  auto at = [&](int i, int j) -> double& { return m[static_cast<std::size_t>(i * n + j)]; };
  const double heat = (dd + 2.0) / (2.0 * (dd - 1.0));
  // rho
  at(0, 2) = k;
  // theta
  at(1, 0) = -heat * k * k * tr.mu_star - tr.zeta_star;
  at(1, 1) = -heat * k * k * tr.kappa_star - 0.5 * tr.zeta_star;
  at(1, 2) = 2.0 / dd * k;
  // u (longitudinal velocity, w_par = i u)
  at(2, 0) = -0.5 * k;
  at(2, 1) = -0.5 * k;
  at(2, 2) = 0.5 * tr.zeta_star - (dd - 1.0) / dd * tr.eta_star * k * k;
  // transverse velocities
  for (int i = 3; i < n; ++i) at(i, i) = 0.5 * tr.zeta_star - 0.5 * tr.eta_star * k * k;
  return m;
}

HydrodynamicModes hcs_modes(int d, const DiluteTransport& tr, double k) {
  const auto m = hcs_mode_matrix(d, tr, k);
  Eigen::Matrix3d longitudinal;
  const int n = d + 2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) longitudinal(i, j) = m[static_cast<std::size_t>(i * n + j)];
  Eigen::EigenSolver<Eigen::Matrix3d> solver(longitudinal, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) throw std::runtime_error("Eigen: eigenvalues of the mode matrix failed");
  HydrodynamicModes modes;
  modes.k_star = k;
  for (int i = 0; i < 3; ++i) modes.longitudinal[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);
  std::sort(modes.longitudinal.begin(), modes.longitudinal.end(),
            [](const auto& a, const auto& b) { return a.real() > b.real(); });
  modes.shear = m[static_cast<std::size_t>(3 * n + 3)];  // diagonal: the shear block is already diagonal
  return modes;
}

double hcs_length_unit(const Gas& gas) {
  validate(gas);
  const double d = gas.d;
  return std::sqrt(2.0) * (d + 2.0) * std::tgamma(0.5 * d) /
         (8.0 * std::pow(std::numbers::pi, 0.5 * (d - 1.0)) * gas.n * std::pow(gas.sigma, d - 1.0));
}

HcsStability hcs_stability(const Gas& gas, double r, SonineApproximation approximation) {
  validate(gas);
  require_restitution(r);
  if (r == 1.0) throw std::invalid_argument("restitution r = 1: the elastic gas does not cool and is stable");
  HcsStability s;
  s.transport = dilute_transport(gas.d, r, approximation);
  const auto& tr = s.transport;
  const double d = gas.d;
  s.length_unit = hcs_length_unit(gas);
  s.k_star_shear = std::sqrt(tr.zeta_star / tr.eta_star);
  const double heat_diffusivity = (d + 2.0) / (2.0 * (d - 1.0)) * (tr.kappa_star - tr.mu_star);
  s.k_star_heat = heat_diffusivity > 0.0 ? std::sqrt(0.5 * tr.zeta_star / heat_diffusivity) : 0.0;
  s.k_shear = s.k_star_shear / s.length_unit;
  s.k_heat = s.k_star_heat / s.length_unit;
  s.L_c_shear = 2.0 * std::numbers::pi / s.k_shear;
  s.L_c_heat = s.k_heat > 0.0 ? 2.0 * std::numbers::pi / s.k_heat : std::numeric_limits<double>::infinity();
  s.collisions_per_unit_s = (d + 2.0) / 4.0 * collision_sonine_factor(tr.a2, approximation);
  return s;
}

BoxStability box_stability(const Gas& gas, double r, double L, SonineApproximation approximation) {
  require_positive("box edge L", L);
  const HcsStability s = hcs_stability(gas, r, approximation);
  BoxStability b;
  b.L = L;
  b.k_min = 2.0 * std::numbers::pi / L;
  b.k_star_min = b.k_min * s.length_unit;
  const HydrodynamicModes modes = hcs_modes(gas.d, s.transport, b.k_star_min);
  b.shear_growth_rate_per_collision = modes.shear / s.collisions_per_unit_s;
  b.longitudinal_growth_rate_per_collision = modes.longitudinal[0].real() / s.collisions_per_unit_s;
  b.shear_unstable = L > s.L_c_shear;
  b.heat_unstable = L > s.L_c_heat;
  return b;
}

}  // namespace haff::theory
