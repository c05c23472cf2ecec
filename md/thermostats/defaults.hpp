#pragma once
// Defaults of the white-noise thermostat that the paper leaves open (its time step dt and the
// initial temperature T0), with the closed forms they are expressed in. The reasoning and the
// measurements behind the numbers are in paper/dt_study.md.
//
// Closed forms (first Sonine order, Enskog level; md/ does not depend on theory/, so they are
// written out here with their sources):
//  - contact value chi: Carnahan & Starling, J. Chem. Phys. 51, 635 (1969) in 3D; Henderson,
//    Mol. Phys. 30, 971 (1975) in 2D;
//  - collision frequency at T = 1: omega_1 = 2 pi^((d-1)/2) / Gamma(d/2) chi n sigma^(d-1) / sqrt(m)
//    (4 sqrt(pi) chi n sigma^2 in 3D);
//  - a2 of the white-noise steady state: 16 (1 - r)(1 - 2 r^2) / [73 + 56 d - 3 r (35 + 8 d)
//    + 30 r^2 (1 - r)] [van Noije & Ernst, Granular Matter 1, 57 (1998)];
//  - steady temperature: heating (A/12)(1 - 1/N) per unit time balances the collisional loss
//    (eps/d)(1 + 3 a2/16) omega_1 T^(3/2), eps = 1 - r^2:
//    Ts = [d (A/12)(1 - 1/N) / (eps omega_1 (1 + 3 a2/16))]^(2/3);
//  - mean free time at Ts: 1 / (omega_1 sqrt(Ts) (1 - a2/16)) (the actual collision rate carries
//    the Sonine factor 1 - a2/16).

#include <cmath>
#include <cstddef>
#include <numbers>

namespace haff::md::thermostat_defaults {

// Kick interval as a fraction of the mean free time at the steady temperature: the largest dt at
// which Ts, a2 and the velocity autocorrelation agree with the dt -> 0 limit within the
// statistical errors of the study (paper/dt_study.md).
inline constexpr double dt_over_mean_free_time = 0.1;

// Initial temperature: the paper starts from an equilibrated elastic gas and lets it cool to the
// steady state (its Fig. 1 shows T(tau)/T(0) falling), so T0 must lie above Ts; T0 = 1 sets the
// unit of velocity (Ts ~ 0.03-0.07 for r = 0.8-0.95 at A = 0.001, n = 0.02), and dt, chosen at Ts
// where the thermostat matters, is then a small fraction of the (shorter) mean free time at T0
// too, where heating is negligible next to cooling.
inline constexpr double T0 = 1.0;

inline double contact_value(int d, double phi) {
  return d == 3 ? (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3) : (1.0 - 7.0 * phi / 16.0) / std::pow(1.0 - phi, 2);
}
inline double packing_fraction(int d, double n, double sigma) {
  return d == 3 ? std::numbers::pi * n * sigma * sigma * sigma / 6.0 : std::numbers::pi * n * sigma * sigma / 4.0;
}
inline double collision_frequency_at_unit_temperature(int d, double n, double sigma, double mass) {
  const double chi = contact_value(d, packing_fraction(d, n, sigma));
  const double prefactor =
      d == 3 ? 4.0 * std::sqrt(std::numbers::pi) * sigma * sigma : 2.0 * std::sqrt(std::numbers::pi) * sigma;
  return prefactor * chi * n / std::sqrt(mass);
}
inline double a2_white_noise(int d, double r) {
  return 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) /
         (73.0 + 56.0 * d - 3.0 * r * (35.0 + 8.0 * d) + 30.0 * r * r * (1.0 - r));
}
inline double steady_temperature(int d, double n, double sigma, double mass, double r, double A, std::size_t N) {
  const double heating = A / 12.0 * (1.0 - 1.0 / static_cast<double>(N));
  const double eps = 1.0 - r * r;
  const double w1 = collision_frequency_at_unit_temperature(d, n, sigma, mass);
  return std::pow(d * heating / (eps * w1 * (1.0 + 3.0 * a2_white_noise(d, r) / 16.0)), 2.0 / 3.0);
}
inline double mean_free_time_at_steady_state(int d, double n, double sigma, double mass, double r, double A,
                                             std::size_t N) {
  const double Ts = steady_temperature(d, n, sigma, mass, r, A, N);
  return 1.0 / (collision_frequency_at_unit_temperature(d, n, sigma, mass) * std::sqrt(Ts) *
                (1.0 - a2_white_noise(d, r) / 16.0));
}
// The default kick interval for these parameters.
inline double dt(int d, double n, double sigma, double mass, double r, double A, std::size_t N) {
  return dt_over_mean_free_time * mean_free_time_at_steady_state(d, n, sigma, mass, r, A, N);
}

}  // namespace haff::md::thermostat_defaults
