#pragma once
// Steady uniform shear flow (USF) of the granular gas of inelastic hard spheres (d = 3) or disks
// (d = 2): flow along x, gradient along y, u_x = a y. Shearing heats, collisions cool, and the
// steady state is a fixed point of the reduced shear rate a* = a/nu_0(T), nu_0 = p/eta_0 (dilute,
// p = nT, eta_0 the first-Sonine elastic viscosity of transport.hpp), fixed by r and the density.
//
// Levels (docs/theory.md, section 15; coefficients re-derived by theory/derivations/shear_moments.py):
//  - grad: Grad's 13-moment distribution f = f_M [1 + m Pi_ij V_i V_j/(2 n T^2)] with the
//    collisional moment linear in Pi: Lambda_ij = -nu_0 p [beta Pi*_ij + zeta* delta_ij],
//    beta = (1+r)(2d+3-3r)/(4d), zeta* = (d+2)(1-r^2)/(4d) [Santos, Garzo & Dufty, Phys. Rev. E
//    69, 061303 (2004); Montanero, Garzo, Santos & Brey, J. Fluid Mech. 389, 391 (1999);
//    Garzo & Santos, Kinetic Theory of Gases in Shear Flows (2003)]. Closed form:
//        P*_yy = P*_zz = 1 - zeta*/beta,  P*_xx = 1 + (d-1) zeta*/beta,
//        a*^2 = d zeta* beta^2 / (2 (beta - zeta*)),  eta* = (beta - zeta*)/beta^2.
//  - grad-nonlinear: the same distribution with the collisional moment kept exactly (it is
//    quadratic in Pi for Grad's f): + lambda1 (Pi*.Pi*)_ij + lambda2 (Pi*:Pi*) delta_ij, which
//    splits P_yy from P_zz [the quadratic Grad solution of Chamorro, Vega Reyes & Garzo, Phys.
//    Rev. E 92, 052205 (2015), here without drag]. Newton iteration from the grad solution.
//  - bgk: the BGK-type kinetic model J -> -beta_B nu_0 (f - f_M) + (zeta/2) d/dV.(V f)
//    [Brey, Dufty & Santos, J. Stat. Phys. 97, 281 (1999)], solved exactly, with
//    beta_B = beta - zeta* so that its Navier-Stokes viscosity is the Boltzmann one at first Sonine.
//    With that choice its second moments in USF are identical to grad's; the model adds the
//    velocity distribution, here its fourth cumulant a2 (Grad's f has a2 = 0 exactly).
// Enskog extension (n > 0): chi scales the collision integrals; the shear displacement a sigma of
// colliding pairs adds, to first order in a and Pi [the structure of Garzo & Dufty, Phys. Rev. E
// 59, 5895 (1999)], -kappa a* (delta_ix delta_jy + delta_iy delta_jx) to Lambda*_ij with
// kappa = 2^(d-2)(1+r)(3r-1) phi chi/(d+2), and the collisional transfer
//   P^c*_ij = 2^(d-2)(1+r) phi chi [delta_ij + 2 Pi*_ij/(d+2)] - c2 a* (delta_ix delta_jy + ...),
//   c2 = 2^(2d+1) d (1+r) phi^2 chi / (pi (d+2)^2);
// the work of the collisional stress, -2 a P^c_xy, enters the trace of Lambda (an exact
// identity), so the exact energy balance a P_xy = -(d/2) n T zeta holds with the total P_xy.
// The density model "chi" keeps only the factor chi of the collision rate (no displacement, no
// collisional transfer): the homogeneous Enskog equation that DSMC solves (docs/dsmc.md), whose
// pressure tensor is then the kinetic one; "boltzmann" is the dilute limit (chi = 1; n only sets
// the units of T and nu_0), what DSMC with dsmc.chi = 1 solves.

#include <optional>
#include <string>
#include <string_view>

#include "theory/statics.hpp"

namespace haff::theory {

enum class ShearModel { grad, grad_nonlinear, bgk };
// enskog: chi and the shear displacement sigma of colliding pairs (a real gas at density n, as
// in EDMD); chi: the rate factor chi only (the DSMC of the homogeneous Enskog equation);
// boltzmann: the dilute limit, chi = 1 and no displacement.
enum class ShearDensityModel { enskog, chi, boltzmann };

// "grad", "grad-nonlinear", "bgk"; throws std::invalid_argument naming `option` otherwise.
ShearModel parse_shear_model(std::string_view name, std::string_view option = "--model");
std::string shear_model_name(ShearModel model);
// "enskog", "chi", "boltzmann".
ShearDensityModel parse_shear_density_model(std::string_view name, std::string_view option = "--density-model");
std::string shear_density_model_name(ShearDensityModel model);

// Collision integrals of a level in units of the dilute nu_0 (before the factor chi).
struct ShearCollisionIntegrals {
  double beta = 0.0;       // relaxation of Pi*: Lambda* contains -chi beta Pi*
  double zeta_star = 0.0;  // cooling rate zeta/nu_0 of the Maxwellian (local equilibrium)
  double lambda1 = 0.0;    // grad-nonlinear: + chi lambda1 (Pi*.Pi*); 0 in 2D (absorbed in lambda2)
  double lambda2 = 0.0;    // grad-nonlinear: + chi lambda2 (Pi*:Pi*) delta
  double bgk_rate = 0.0;   // bgk: beta_B = beta - zeta*
};
ShearCollisionIntegrals shear_collision_integrals(int d, double r, ShearModel model);

// Enskog coefficients of the shear displacement (all zero at n = 0).
struct ShearEnskogTerms {
  double phi = 0.0;
  double chi = 1.0;
  double kappa = 0.0;           // Lambda*_xy gets -kappa a*
  double transfer = 0.0;        // 2^(d-2)(1+r) phi chi: P^c* = transfer (delta + 2 Pi*/(d+2)) - ...
  double transfer_shear = 0.0;  // c2: P^c*_xy gets -c2 a*
};
// With ShearDensityModel::chi only chi is set (the other terms are zero); boltzmann: chi = 1 too.
ShearEnskogTerms shear_enskog_terms(int d, double phi, double r, ShearDensityModel density = ShearDensityModel::enskog);

// The steady state. All P are reduced by n T (T the peculiar temperature), rates by the dilute
// nu_0(T). P_zz is meaningful for d = 3 only (NaN for d = 2).
struct ShearState {
  int d = 3;
  double r = 1.0;
  ShearModel model = ShearModel::grad;
  ShearDensityModel density = ShearDensityModel::enskog;
  double a_star = 0.0;                                        // a/nu_0(T)
  double P_xx = 1.0, P_yy = 1.0, P_zz = 1.0, P_xy = 0.0;      // total (kinetic + collisional)
  double Pk_xx = 1.0, Pk_yy = 1.0, Pk_zz = 1.0, Pk_xy = 0.0;  // kinetic part
  double eta_star = 1.0;                                      // -P_xy/(a eta_0(T)) = -P*_xy/a*
  double zeta_star = 0.0;                                     // zeta/nu_0(T) of the steady state
  double a2 = 0.0;  // fourth cumulant of V: 0 for Grad's f, the BGK solution's for bgk
  double phi = 0.0, chi = 1.0;
  ShearCollisionIntegrals integrals;
  ShearEnskogTerms enskog;
  int iterations = 0;  // Newton steps (grad-nonlinear), 0 for the closed forms
};

// Steady USF at packing fraction phi (0: the Boltzmann limit). r = 1 gives the elastic limit
// a* = 0, P* = (1 + 2^(d-1) phi chi) I, eta* = the Enskog first-Sonine viscosity / eta_0.
ShearState uniform_shear_state(int d, double r, double phi, ShearModel model,
                               ShearDensityModel density = ShearDensityModel::enskog);
ShearState uniform_shear_state(const Gas& gas, double r, ShearModel model,
                               ShearDensityModel density = ShearDensityModel::enskog);

// Steady temperature of a gas sheared at rate a: a* = a/nu_0(T) with nu_0 proportional to
// sqrt(T), so T = (a/(a* nu_0(T = 1)))^2. Empty for r = 1 (no steady state: the elastic gas
// heats for ever).
std::optional<double> steady_shear_temperature(const Gas& gas, const ShearState& state, double a);

// Navier-Stokes (small a*) viscosity of the level, eta_NS/eta_0: the a* -> 0 limit of eta*, i.e.
// (1 + kappa)(1 + 2 transfer/(d+2))/(chi beta) + c2 (= 1/beta dilute; the Enskog first-Sonine
// viscosity at r = 1). With second_sonine the kinetic part (the first term) carries the elastic
// factor [eta]_2/[eta]_1 of elastic_viscosity_second_sonine_factor(d).
double shear_viscosity_navier_stokes(int d, double r, double phi, bool second_sonine = false,
                                     ShearDensityModel density = ShearDensityModel::enskog);

// Viscous heating at the Navier-Stokes level: dT/dt = -(2/(d n)) a P_xy - zeta T with
// P_xy = -eta_NS a, zeta = chi zeta_0(T). At r = 1 this is the elastic gas sheared from rest
// (the elastic-limit check), with eta_NS the Chapman-Enskog viscosity (first or second Sonine).
struct ViscousHeating {
  double eta = 0.0;  // eta_NS(T), first Sonine
  double eta_second_sonine = 0.0;
  double heating = 0.0;  // (2/(d n)) eta a^2
  double heating_second_sonine = 0.0;
  double cooling = 0.0;  // zeta T
  double dT_dt = 0.0;    // heating - cooling
  double dT_dt_second_sonine = 0.0;
};
ViscousHeating viscous_heating(const Gas& gas, double r, double a, double T,
                               ShearDensityModel density = ShearDensityModel::enskog);

}  // namespace haff::theory
