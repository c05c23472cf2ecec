#pragma once
// Heating rate of the white-noise ("kick") thermostat.
//
// Each step of length dt adds sqrt(A dt) xi to every velocity component, xi independent of the
// velocities with zero mean and variance s^2, then removes the centre-of-mass velocity. The
// added variance per component is A s^2 dt, minus the part carried off with the centre of mass,
// a fraction 1/N, so T = m <v_x^2> grows by H dt with
//     H = m A s^2 (1 - 1/N)
// whatever dt is (the kick is independent of all earlier velocities: it adds variance, never
// correlation). For xi uniform on [-1/2, 1/2] (the seed paper's kick), s^2 = 1/12:
// H = m (A/12)(1 - 1/N). [Williams & MacKintosh, Phys. Rev. E 54, R9 (1996), for the
// white-noise driving; the uniform variance 1/12 and the factor (1 - 1/N) follow from the
// algorithm itself.]

#include "theory/closed_form/noise.hpp"

namespace haff::theory {

struct WhiteNoiseHeating {
  double amplitude = 0.0;                                       // A (velocity^2 per unit time per unit variance)
  double noise_variance = closed_form::uniform_noise_variance;  // s^2 of xi per component (uniform on [-1/2, 1/2])
  long long particles = 0;                                      // N; 0 means the thermodynamic limit (no 1/N term)
};

// The variance of xi uniform on [-1/2, 1/2].
inline constexpr double uniform_kick_variance = closed_form::uniform_noise_variance;

// H = m A s^2 (1 - 1/N) in temperature per unit time. Throws for A < 0, s^2 <= 0, N = 1 or
// N < 0 (N = 1 removes all the heat with the centre of mass).
double heating_rate(const WhiteNoiseHeating& heating, double mass = 1.0);

}  // namespace haff::theory
