#pragma once
// Navier-Stokes transport coefficients of the dilute granular gas at first Sonine order
// [Brey, Dufty, Kim & Santos, Phys. Rev. E 58, 4638 (1998) (BDKS)], and self-diffusion
// (Enskog level, chi included exactly since self-diffusion has no collisional transfer at this
// order) [Brey, Ruiz-Montero, Cubero & Garcia-Rojo, Phys. Fluids 12, 876 (2000)].
//
// Reduced units (stars): rates in units of nu_0 = n T/eta_0, coefficients in units of their
// elastic first-Sonine values eta_0, kappa_0 (kappa_0 T/n for mu). Every collision integral below
// was re-derived (theory/derivations/collision_moments.py, exact sympy + Monte Carlo check):
//   zeta*    = (d+2)/(4d) (1 - r^2)(1 + 3a2/16)
//   nu_eta*  = (1+r)(2d + 3 - 3r)/(4d) (1 - a2/32)
//   nu_kap*  = (1+r)/d [(d-1)/2 + 3(d+8)(1-r)/16 + (4 + 5d - 3(4-d) r) a2/512]
//   eta*     = 1/(nu_eta* - zeta*/2)
//   kappa*   = (d-1)/d (1 + 2a2)/(nu_kap* - 2 zeta*)
//   mu*      = 2 zeta* [kappa* + (d-1) a2/(d zeta*)] / (2 nu_kap* - 3 zeta*)
// The zeta*/2, 2 zeta* and 3 zeta*/2 shifts come from the time dependence of the cooling
// reference state (Chapman-Enskog around the HCS); the sources (1 + 2a2) and (d-1) a2/d from the
// non-Maxwellian HCS distribution (docs/theory.md).

#include "theory/sonine.hpp"
#include "theory/statics.hpp"

namespace haff::theory {

struct DiluteTransport {
  double a2 = 0.0;
  double zeta_star = 0.0;
  double nu_eta_star = 0.0;
  double nu_kappa_star = 0.0;
  double eta_star = 0.0;
  double kappa_star = 0.0;
  double mu_star = 0.0;
};

// BDKS coefficients for the HCS of a dilute gas with a2 of the chosen approximation (linear:
// van Noije & Ernst; maxwellian: a2 = 0; nonlinear: the BP root, used in the same linear
// formulas since BDKS keep a2 to first order).
DiluteTransport dilute_transport(int d, double r, SonineApproximation approximation = SonineApproximation::linear);
// The same with an explicit a2.
DiluteTransport dilute_transport_with_a2(int d, double r, double a2);

// Elastic first-Sonine (Chapman-Cowling first approximation) shear viscosity of the dilute gas,
// eta_0 = (d+2) Gamma(d/2) / (8 pi^((d-1)/2)) sqrt(m T)/sigma^(d-1)  (3D: 5/(16 sigma^2) sqrt(m T/pi)).
double elastic_shear_viscosity(const Gas& gas, double T);
// The elastic shear viscosity in the second Sonine approximation relative to the first,
// [eta]_2/[eta]_1 = M11 M22/(M11 M22 - M12^2) with the brackets of Phi(c) and Phi(c)((d+4)/2 - c^2):
// 205/202 = 1 + 3/202 in 3D [Chapman & Cowling 1970, ch. 10], 51/50 in 2D (derived in
// theory/derivations/shear_moments.py, which also reproduces 3/202). Higher approximations add
// about 0.1 per cent in 3D (1.016 in all).
double elastic_viscosity_second_sonine_factor(int d);
// kappa_0 = d(d+2)/(2(d-1)) eta_0/m  (3D: 75/(64 sigma^2) sqrt(T/(pi m))).
double elastic_thermal_conductivity(const Gas& gas, double T);
// nu_0 = n T / eta_0 (dilute), the unit of the starred rates: 4 omega_M(chi = 1)/(d+2).
double reference_collision_frequency(const Gas& gas, double T);

// First-Sonine closure of the tagged-particle problem (self-diffusion and velocity
// autocorrelation; vacf.hpp): the trial function for the conditional velocity distribution.
enum class TaggedParticleClosure {
  none,      // Maxwellian level: nu_D = (1 + r)/d omega_M
  standard,  // Maxwellian weight: nu_D = (1 + r)/d omega_M (1 - a2/32) [Brey et al. 2000;
             // Garzo & Montanero, Phys. Rev. E 69, 021301 (2004)]
  modified,  // HCS weight: nu_D = (1 + r)/d omega_M (1 + 3a2/16), the exact initial slope zeta/(1 - r)
             // [the modified Sonine approximation of Garzo, Santos & Montanero, Physica A 376, 94 (2007)]
};

// nu_D / [(1 + r)/d omega_M]: 1, 1 - a2/32 (exact in a2), or the cooling factor (1 + 3a2/16 at
// linear order, (1 + 3a2/32)^2 with the a2^2 terms). Re-derived in collision_moments.py.
double tagged_particle_sonine_factor(double a2, TaggedParticleClosure closure,
                                     SonineApproximation approximation = SonineApproximation::linear);

// Tagged-particle velocity relaxation rate nu_D per unit time (Enskog level: proportional to chi).
double self_diffusion_rate(const Gas& gas, double r, double T, double a2 = 0.0,
                           TaggedParticleClosure closure = TaggedParticleClosure::standard,
                           SonineApproximation approximation = SonineApproximation::linear);

// Elastic Enskog self-diffusion coefficient (first approximation): D = d T/(2 m omega_M), i.e.
// 3D: 3/(8 n sigma^2 chi) sqrt(T/(pi m)); 2D: 1/(2 n sigma chi) sqrt(T/(pi m)).
double self_diffusion_elastic(const Gas& gas, double T);
// Free cooling: D = (T/m)/(nu_D - zeta/2) [Brey et al. 2000]: the velocity autocorrelation integrated
// over the past, where T was higher (docs/theory.md).
double self_diffusion_hcs(const Gas& gas, double r, double T, double a2 = 0.0,
                          TaggedParticleClosure closure = TaggedParticleClosure::standard,
                          SonineApproximation approximation = SonineApproximation::linear);
// Heated steady state (T constant): D = (T/m)/nu_D.
double self_diffusion_steady(const Gas& gas, double r, double T, double a2 = 0.0,
                             TaggedParticleClosure closure = TaggedParticleClosure::standard,
                             SonineApproximation approximation = SonineApproximation::linear);

}  // namespace haff::theory
