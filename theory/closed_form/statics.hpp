#pragma once
// Statics of hard spheres (d = 3) and disks (d = 2) in closed form, header-only and standard
// library only, so that md/ (configuration defaults, placement) and theory/ compute them from one
// source. Arguments are not validated here: theory/statics.hpp wraps them with checks.

#include <cmath>
#include <numbers>

namespace haff::theory::closed_form {

// Volume of a particle of unit diameter: pi/6 (sphere), pi/4 (disk).
inline double unit_particle_volume(int d) {
  return d == 3 ? std::numbers::pi / 6.0 : std::numbers::pi / 4.0;
}

// Packing fraction phi = n v_d sigma^d.
inline double packing_fraction(int d, double n, double sigma) {
  return d == 3 ? std::numbers::pi * n * sigma * sigma * sigma / 6.0 : std::numbers::pi * n * sigma * sigma / 4.0;
}

// Number density at packing fraction phi.
inline double number_density(int d, double phi, double sigma) {
  return phi / (unit_particle_volume(d) * std::pow(sigma, d));
}

// Close packing: pi/sqrt(18) (FCC/HCP spheres), pi/sqrt(12) (hexagonal disks).
inline double close_packing_fraction(int d) {
  return d == 3 ? std::numbers::pi / std::sqrt(18.0) : std::numbers::pi / std::sqrt(12.0);
}

// Pair correlation at contact: Carnahan & Starling, J. Chem. Phys. 51, 635 (1969) in 3D;
// Henderson, Mol. Phys. 30, 971 (1975) in 2D.
inline double contact_value(int d, double phi) {
  return d == 3 ? (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3) : (1.0 - 7.0 * phi / 16.0) / std::pow(1.0 - phi, 2);
}

}  // namespace haff::theory::closed_form
