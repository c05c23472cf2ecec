#pragma once
// Statics of a mixture of hard spheres (d = 3) or disks (d = 2) with diameters sigma_i and mole
// fractions x_i at total number density n, in closed form, header-only and standard library only
// (see statics.hpp for why): theory/mixture.hpp builds the kinetic theory on these contact
// values and the DSMC solver takes its per-pair Enskog factors from them. Arguments are not
// validated here (theory/mixture.hpp does).
//
// Pair correlation at contact chi_ij = G_d(phi, z_ij), with the size moments
// M_k = sum_l x_l sigma_l^k, sigma_ij = (sigma_i + sigma_j)/2 and
//   z_ij = (sigma_i sigma_j / sigma_ij) M_(d-1) / M_d
// (z = 1 for equal diameters):
//   3D, Boublik-Mansoori-Carnahan-Starling-Leland [Boublik, J. Chem. Phys. 53, 471 (1970);
//       Mansoori, Carnahan, Starling & Leland, J. Chem. Phys. 54, 1523 (1971)]:
//       G_3 = 1/(1 - phi) + (3/2) phi z/(1 - phi)^2 + (1/2) phi^2 z^2/(1 - phi)^3,
//       i.e. 1/(1 - xi3) + 3 xi2 D_ij/(1 - xi3)^2 + 2 xi2^2 D_ij^2/(1 - xi3)^3 with
//       xi_k = (pi/6) n M_k and D_ij = sigma_i sigma_j/(sigma_i + sigma_j) (the contact values that
//       go with the BMCSL equation of state, also called BGHLL after Boublik, Grundke & Henderson
//       and Lee & Levesque);
//   2D, the matching form for disks [Jenkins & Mancini, J. Appl. Mech. 54, 27 (1987)]:
//       G_2 = 1/(1 - phi) + (9/16) phi z/(1 - phi)^2.
// Both are linear (2D) or quadratic (3D) in z and reduce at z = 1 to the one-component contact
// values of statics.hpp, Carnahan-Starling (1 - phi/2)/(1 - phi)^3 and Henderson
// (1 - 7 phi/16)/(1 - phi)^2 [the "universality" form of Santos, Yuste & Lopez de Haro,
// J. Chem. Phys. 117, 5785 (2002), in which g_ij depends on the mixture only through phi and z_ij].

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "theory/closed_form/statics.hpp"

namespace haff::theory::closed_form {

// M_k = sum_l x_l sigma_l^k.
inline double size_moment(std::span<const double> fractions, std::span<const double> sigmas, int k) {
  double m = 0.0;
  for (std::size_t l = 0; l < sigmas.size(); ++l) m += fractions[l] * std::pow(sigmas[l], k);
  return m;
}

// phi = n v_d M_d, v_d the volume of a particle of unit diameter (pi/6, pi/4).
inline double mixture_packing_fraction(int d, double n, std::span<const double> fractions,
                                       std::span<const double> sigmas) {
  return n * unit_particle_volume(d) * size_moment(fractions, sigmas, d);
}

// G_d(phi, z) above.
inline double mixture_contact_value(int d, double phi, double z) {
  const double h = 1.0 / (1.0 - phi);
  if (d == 3) return h + 1.5 * phi * z * h * h + 0.5 * phi * phi * z * z * h * h * h;
  return h + 9.0 / 16.0 * phi * z * h * h;
}

// z_ij for diameters sigma_i, sigma_j and the moments M_(d-1), M_d.
inline double mixture_contact_parameter(double sigma_i, double sigma_j, double moment_d_minus_1, double moment_d) {
  return 2.0 * sigma_i * sigma_j / (sigma_i + sigma_j) * moment_d_minus_1 / moment_d;
}

// chi_ij of every pair, row-major s x s (symmetric).
inline std::vector<double> mixture_contact_values(int d, double n, std::span<const double> fractions,
                                                  std::span<const double> sigmas) {
  const std::size_t s = sigmas.size();
  const double phi = mixture_packing_fraction(d, n, fractions, sigmas);
  const double m_low = size_moment(fractions, sigmas, d - 1);
  const double m_d = size_moment(fractions, sigmas, d);
  std::vector<double> chi(s * s);
  for (std::size_t i = 0; i < s; ++i)
    for (std::size_t j = 0; j < s; ++j)
      chi[i * s + j] = mixture_contact_value(d, phi, mixture_contact_parameter(sigmas[i], sigmas[j], m_low, m_d));
  return chi;
}

}  // namespace haff::theory::closed_form
