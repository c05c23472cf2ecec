#pragma once
// Exact finite-N properties of the elastic hard-sphere gas in equilibrium at fixed energy and
// zero total momentum (the state an elastic run is in).
//
// For hard spheres the positions decouple from the velocities, and the velocities are uniformly
// distributed on the sphere sum_i |c_i|^2 = N d T/m within the n = d(N - 1)-dimensional subspace of
// zero total momentum (the microcanonical ensemble). With c scaled by the instantaneous
// temperature (c = v/sqrt(T/m), so sum |c_i|^2 = N d), one component of one particle is
// c = sqrt(n) u with u a coordinate of a uniform point on the unit sphere S^(n-1), so
//     c^2/n ~ Beta(1/2, (n - 1)/2),
// and the fourth cumulant of the snapshot is a2 = n/(n + 2) - 1 = -2/(n + 2) (from
// E[(u_1^2 + ... + u_d^2)^2] = d(d + 2)/(n(n + 2))). Both tend to the Maxwellian values as N grows;
// at N = 1000 in 3D a2 = -6.7e-4, which a long run resolves.

namespace haff::validation {

// Degrees of freedom of the velocities at fixed total momentum: d (N - 1).
double velocity_degrees_of_freedom(int d, long long N);

// a2 = -2/(n + 2) of a snapshot of the microcanonical gas.
double microcanonical_a2(int d, long long N);

// P(c <= x) for one scaled velocity component of the microcanonical gas (Beta distribution of
// c^2/n, GSL's gsl_cdf_beta_P); N <= 0 gives the Gaussian limit.
double microcanonical_component_cdf(double x, int d, long long N);

}  // namespace haff::validation
