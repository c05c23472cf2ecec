#pragma once
// The second Sonine approximation of the velocity distribution of the homogeneous granular gas:
// f(c) = phi_M(c) [1 + a2 S2(c^2) + a3 S3(c^2)], S3(x) = -x^3/6 + (d+4)x^2/4 - (d+2)(d+4)x/8 +
// d(d+2)(d+4)/48, with the collision moments mu_2, mu_4, mu_6 linear in a2 and a3 and the
// stationarity of the fourth and sixth moments solved for (a2, a3). Brilliantov & Poeschel
// [Europhys. Lett. 74, 424 (2006)] showed that a3 is of the same order as a2, so that the
// first Sonine a2 (theory/sonine.hpp) carries an error of that order; Santos & Montanero
// [Granular Matter 11, 157 (2009)] compare such estimates with simulations. The moment
// coefficients were derived here for every d (theory/derivations/second_sonine.py, sympy,
// reusing collision_moments.py); they contain the first-Sonine ones of van Noije & Ernst.
//
// Its use in haff: the change of a2 from the first to the second approximation measures the
// truncation error of the first Sonine a2 that the checks against simulation must allow.

#include "theory/sonine.hpp"

namespace haff::theory {

struct SecondSonineCoefficients {
  double a2;
  double a3;
};

// The collision moments in units of U_d (theory/sonine.hpp): mu_p = U_d (c + c_a2 a2 + c_a3 a3),
// p = 2, 4, 6, each as {c, c_a2, c_a3}.
struct SecondSonineMoments {
  double mu2[3], mu4[3], mu6[3];
};
SecondSonineMoments second_sonine_moments(int d, double r);

// (a2, a3) from the fourth- and sixth-moment balances, linearised in a2 and a3:
// HCS:         mu_4 = (d+2)(1 + a2) mu_2,  mu_6 = (3/4)(d+2)(d+4)(1 + 3a2 - a3) mu_2
// white noise: mu_4 = (d+2) mu_2,          mu_6 = (3/4)(d+2)(d+4)(1 + a2) mu_2
// (<c^4> = d(d+2)(1 + a2)/4 and <c^6> = d(d+2)(d+4)(1 + 3a2 - a3)/8 for this f; the white-noise
// forms follow from the Fokker-Planck heating (H/2m) laplacian_v f).
SecondSonineCoefficients second_sonine(int d, double r, SonineState state);

}  // namespace haff::theory
