#pragma once
// Equilibrium and homogeneous-state statics of hard spheres (d = 3) and hard disks (d = 2).
// Units: lengths in sigma (diameter) unless sigma is given, number density n = N/V.

#include "theory/preconditions.hpp"

namespace haff::theory {

// The gas: dimension, number density, diameter and particle mass. Temperatures are in energy
// units (T = m <v^2>/d), so with m = sigma = 1 the thermal speed sqrt(T/m) is the unit of speed.
struct Gas {
  int d = 3;
  double n = 0.02;
  double sigma = 1.0;
  double mass = 1.0;
};

// Throws std::invalid_argument if d, n, sigma or mass are out of range (see checks.hpp).
void validate(const Gas& gas);

// Packing fraction phi = n pi^(d/2) sigma^d / (2^d Gamma(d/2 + 1)): pi n sigma^3/6 in 3D,
// pi n sigma^2/4 in 2D.
double packing_fraction(int d, double n, double sigma = 1.0);
double packing_fraction(const Gas& gas);

// Pair correlation at contact chi(phi).
// 3D: Carnahan & Starling, J. Chem. Phys. 51, 635 (1969): (1 - phi/2)/(1 - phi)^3.
// 2D: Henderson, Mol. Phys. 30, 971 (1975): (1 - 7 phi/16)/(1 - phi)^2.
// Rejects phi outside [0, phi_max) where phi_max is close packing (pi/sqrt(18) in 3D,
// pi/sqrt(12) in 2D); the formulas themselves are accurate only in the fluid range.
double contact_value(int d, double phi);
double contact_value(const Gas& gas);

// d ln chi / d ln phi, needed by the density derivative of the cooling rate (stability).
double contact_value_log_derivative(int d, double phi);

// Close packing fraction in d dimensions.
double close_packing_fraction(int d);

// Equation of state p/(n T) of the homogeneous state at the Enskog level (virial route).
// Elastic: 1 + 2^(d-1) phi chi. Inelastic: 1 + 2^(d-2) (1 + r) phi chi, because the momentum
// carried across contact per collision is (1 + r)/2 of the elastic one while the collision rate
// times the mean squared normal relative velocity is unchanged (a second moment, free of a2)
// [Garzo & Dufty, Phys. Rev. E 59, 5895 (1999), hydrostatic pressure p*].
double compressibility_factor(int d, double phi, double r = 1.0);

}  // namespace haff::theory
