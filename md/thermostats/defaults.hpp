#pragma once
// Defaults of the white-noise thermostat that the paper leaves open (its time step dt and the
// initial temperature T0), with the closed forms they are expressed in. The reasoning and the
// measurements behind the numbers are in paper/dt_study.md.
//
// Closed forms (first Sonine order, Enskog level), from theory's header-only part
// (theory/closed_form/): the contact value chi, the collision frequency omega_1 at T = 1, a2 of the
// white-noise steady state and the heating rate; and, from them,
//  - steady temperature: heating (A/12)(1 - 1/N) per unit time balances the collisional loss
//    (eps/d)(1 + 3 a2/16) omega_1 T^(3/2), eps = 1 - r^2:
//    Ts = [d (A/12)(1 - 1/N) / (eps omega_1 (1 + 3 a2/16))]^(2/3);
//  - mean free time at Ts: 1 / (omega_1 sqrt(Ts) (1 - a2/16)) (the actual collision rate carries
//    the Sonine factor 1 - a2/16).

#include <cmath>
#include <cstddef>

#include "theory/closed_form/collisions.hpp"
#include "theory/closed_form/noise.hpp"
#include "theory/closed_form/sonine.hpp"

namespace haff::md::thermostat_defaults {

namespace closed_form = theory::closed_form;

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

inline double steady_temperature(int d, double n, double sigma, double mass, double r, double A, std::size_t N) {
  const double heating = closed_form::uniform_heating_rate(A, N);
  const double eps = 1.0 - r * r;
  const double w1 = closed_form::collision_frequency_at_unit_temperature(d, n, sigma, mass);
  return std::pow(d * heating / (eps * w1 * (1.0 + 3.0 * closed_form::a2_linear(d, r, true) / 16.0)), 2.0 / 3.0);
}
inline double mean_free_time_at_steady_state(int d, double n, double sigma, double mass, double r, double A,
                                             std::size_t N) {
  const double Ts = steady_temperature(d, n, sigma, mass, r, A, N);
  return 1.0 / (closed_form::collision_frequency_at_unit_temperature(d, n, sigma, mass) * std::sqrt(Ts) *
                (1.0 - closed_form::a2_linear(d, r, true) / 16.0));
}
// The default kick interval for these parameters.
inline double dt(int d, double n, double sigma, double mass, double r, double A, std::size_t N) {
  return dt_over_mean_free_time * mean_free_time_at_steady_state(d, n, sigma, mass, r, A, N);
}

}  // namespace haff::md::thermostat_defaults
