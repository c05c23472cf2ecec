#pragma once
// Static structure of the velocity and density fields from linear fluctuating hydrodynamics.
//
// Heated gas (white-noise thermostat, steady state) [T. P. C. van Noije, M. H. Ernst, E. Trizac
// and I. Pagonabarraga, Phys. Rev. E 59, 4326 (1999)]: the linearised Navier-Stokes equations
// around the homogeneous steady state with two noises, the internal (Landau-Lifshitz) noise of
// strength fixed by the fluctuation-dissipation relation at the local temperature, and the
// thermostat's kicks, which add momentum (and energy) independently of k. With
//   R = rho_k / sqrt(N), P = khat.j_k / sqrt(N T/m) (times -i), Q = (n/T) dT_k / sqrt(N),
// and X_perp = j_perp_k / sqrt(N T/m) per transverse component, the stationary variances give
//   S(k) = <R^2>,  m S_par / T = <P^2>,  m S_perp / T = <X_perp^2> = 1 + zeta / (2 nu k^2),
// nu = eta/(m n) the kinematic viscosity: the transverse correlation length is
// xi_perp = sqrt(2 nu / zeta). The longitudinal block (R, Q, P) is a 3 x 3 Ornstein-Uhlenbeck
// process whose stationary covariance solves the Lyapunov equation M C + C M^T + B = 0 (Eigen).
// Everything is a ratio of rates that all scale as sqrt(T), so S/T does not depend on T (nor on
// the heating amplitude); T enters only through the decay rates in the t clock.
//
// Transport coefficients (docs/theory.md names every approximation):
//   eta   = eta_0 / (chi nu_eta*),  kappa = kappa_0 (d-1)/d (1 + 2 a2) / (chi nu_kappa*),
// the first-Sonine kinetic parts of the white-noise-heated gas under steady-state conditions
// [V. Garzo and J. M. Montanero, Physica A 313, 336 (2002)], with the collision rates nu_eta*,
// nu_kappa* of theory/transport.hpp at the heated a2 [van Noije & Ernst 1998] and Enskog's chi in
// the collision frequency; collisional transfer (O(phi)) is left out; mu (the heat flux driven by
// density gradients) is left out; no bulk viscosity (dilute). Longitudinal viscosity
// nu_l = 2 (d-1)/d nu. Cooling zeta(n, T) prop. to n chi(n) T^(1/2), so
// delta(zeta T) = zeta T [(1 + dln chi/dln phi) dn/n + (3/2) dT/T].
// Pressure p = n T Z with Enskog's Z (theory/statics.hpp), dp/dn|_T = T/S0.
//
// S(k) at large k: hydrodynamics gives S0 in the elastic limit; the equilibrium S_eq(k) of
// hard spheres to first order in density (second virial coefficient) carries the k dependence,
// and the inelastic excess is added: S(k) = S_eq(k) + S_hydro(k) - S0 (additive matching).
//
// Free cooling [T. P. C. van Noije, M. H. Ernst, R. Brito and J. A. G. Orza, Phys. Rev. Lett.
// 79, 411 (1997); R. Brito and M. H. Ernst, Europhys. Lett. 43, 497 (1998)]: the shear mode of
// theory/stability.hpp, lambda_perp = zeta*/2 - eta* k*^2 / 2 per unit s, gives for
// X = m S_perp / T
//   dX/ds = 2 lambda_perp X + eta* k*^2,  X(0) = 1,
//   X(tau) = X_inf + (1 - X_inf) exp(2 lambda_perp tau / c),  X_inf = eta* k*^2 / (eta* k*^2 - zeta*),
// c = dtau/ds (theory/stability.hpp). Below k_c the exponent is positive and X grows without bound.

#include <vector>

#include "theory/heating.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"

namespace haff::theory {

// Rates per unit time and lengths in sigma, at temperature T.
struct HeatedHydrodynamics {
  double T = 1.0;      // the steady temperature (1 for r = 1 without heating: ratios only)
  double a2 = 0.0;     // white-noise a2
  double chi = 1.0;    // contact value
  double zeta = 0.0;   // cooling rate
  double omega = 0.0;  // collision frequency per particle (d tau / dt)
  double nu = 0.0;     // kinematic shear viscosity eta / (m n)
  double nu_longitudinal = 0.0;
  double thermal_diffusivity = 0.0;  // 2 kappa / (d n)
  double Z = 1.0;                    // p / (n T)
  double S0 = 1.0;                   // T / (dp/dn)_T
  double chi_log_derivative = 0.0;
  double xi_perp = 0.0;  // sqrt(2 nu / zeta); infinite for r = 1
};

// Transport and thermodynamics of the heated gas. For r < 1 at the steady temperature of
// `heating` (heating amplitude > 0); for r = 1 at T = 1 with zeta = 0.
HeatedHydrodynamics heated_hydrodynamics(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                                         SonineApproximation approximation = SonineApproximation::linear);

struct HeatedStructure {
  HeatedHydrodynamics hydro;
  std::vector<double> k;
  std::vector<double> S;              // S(k)
  std::vector<double> S_par;          // m S_par / T
  std::vector<double> S_perp;         // m S_perp / T
  std::vector<double> S_equilibrium;  // S_eq(k), second virial
  double xi_perp = 0.0;               // transverse correlation length
  double xi_par = 0.0;                // longitudinal: lim k^2 (m S_par/T - 1) = 1/xi_par^2
  // Long-range tails of the pair velocity correlation (3D): m <c_i.rhat c_j.rhat>/T -> A_par / r and
  // m <c_i,perp . c_j,perp>/((d-1) T) -> A_perp / r, A_par = 1/(4 pi n xi_perp^2),
  // A_perp = (1/xi_perp^2 + 1/xi_par^2)/(8 pi n). 2D: logarithmic, set to 0.
  double tail_par = 0.0;
  double tail_perp = 0.0;
  // Decay rate of F_perp(k; w, w + lag): nu k^2 per unit time and nu k^2 / omega per collision.
  std::vector<double> shear_rate_t;
  std::vector<double> shear_rate_tau;
};

HeatedStructure heated_structure(const Gas& gas, double r, const WhiteNoiseHeating& heating,
                                 const std::vector<double>& k,
                                 SonineApproximation approximation = SonineApproximation::linear);

// Hard-sphere (disk) equilibrium S(k) to first order in density: 1 - n int (1 - exp(-u/T)) e^{ik.r}.
double equilibrium_structure_factor(const Gas& gas, double k);

// The distinct |k| of a periodic cube of edge L up to |n|^2 <= n2_max (the exact shells of
// observables/structure_factor), followed by `extra` log-spaced values up to k_max.
std::vector<double> box_wave_numbers(int d, double L, int n2_max, int extra, double k_max);

// Free cooling: X(tau) = m S_perp(k, tau) / T from the shear mode, at each tau.
std::vector<double> cooling_transverse_structure(const Gas& gas, double r, double k, const std::vector<double>& tau,
                                                 SonineApproximation approximation = SonineApproximation::linear);
// The shear mode's growth rate of X per collision, 2 lambda_perp / c (negative above k_c).
double cooling_transverse_rate(const Gas& gas, double r, double k,
                               SonineApproximation approximation = SonineApproximation::linear);

}  // namespace haff::theory
