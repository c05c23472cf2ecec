#pragma once
// Kinetic theory of a homogeneous mixture of s species of smooth inelastic hard spheres (d = 3)
// or disks (d = 2) at the Enskog level: masses m_i, diameters sigma_i, mole fractions x_i, pair
// restitutions r_ij = r_ji, total number density n (docs/theory.md, section 14).
//
// Partial temperatures T_i = m_i <|v - u|^2>_i / d (u the mass-averaged velocity) and the
// temperature of the mixture T = sum_i x_i T_i. Each species loses energy at its own partial
// cooling rate, dT_i/dt = -zeta_i T_i (+ H_i under white noise). At the Maxwellian level (every
// species Maxwellian at its own T_i) the Enskog collision integral gives zeta_i = sum_j zeta_ij,
//   zeta_ij = C_d n_j chi_ij sigma_ij^(d-1) mu_ji (1 + r_ij) sqrt(T_i/m_i + T_j/m_j)
//             [2 mu_ij (1 - T_j/T_i) + (1 - r_ij) mu_ji (1 + m_i T_j / (m_j T_i))],
// C_d = S_d sqrt(2/pi) / d = 2^(3/2) pi^((d-1)/2) / (d Gamma(d/2)), mu_ij = m_i/(m_i + m_j),
// sigma_ij = (sigma_i + sigma_j)/2 and chi_ij the mixture contact values of
// closed_form/mixture_statics.hpp [Garzo & Dufty, Phys. Rev. E 60, 5706 (1999), eq. for zeta_i;
// re-derived here, theory/derivations/mixture_sonine.py]. The first term exchanges energy
// between species (it vanishes at equal temperatures), the second dissipates it. The
// homogeneous cooling state (HCS) is the state in which every T_i decays at the same rate,
// zeta_1 = ... = zeta_s; under white noise the steady state has zeta_i T_i = H_i for every i.
//
// The first Sonine level gives every species the trial distribution
// phi_i [1 + a_i S2(m_i v^2/(2 T_i))], with the rates of theory/mixture_sonine_rates.hpp linear
// in the a_i: the a_i follow from the fourth-moment balances at given temperatures (a linear
// system), the temperature ratios from the (non-linear) conditions above with the a_i included.

#include <cstddef>
#include <span>
#include <vector>

#include "theory/closed_form/noise.hpp"
#include "theory/sonine.hpp"

namespace haff::theory {

struct MixtureSpecies {
  double mass = 1.0;
  double sigma = 1.0;
  double fraction = 1.0;  // mole fraction x_i >= 0 (0: a tracer species)
};

struct Mixture {
  int d = 3;
  double n = 0.02;  // total number density N/V
  std::vector<MixtureSpecies> species;
  std::vector<double> restitution;  // r_ij, row-major s x s, symmetric

  [[nodiscard]] std::size_t size() const { return species.size(); }
  [[nodiscard]] double r(std::size_t i, std::size_t j) const { return restitution[i * species.size() + j]; }
};

// Throws std::invalid_argument naming the quantity: d not 2 or 3, n <= 0, no species, a mass or
// diameter <= 0, a fraction < 0, fractions not summing to 1 (to 1e-9), a restitution matrix of
// the wrong size, not symmetric or with an entry outside (0, 1], a packing fraction at or above
// the one-component close packing.
void validate(const Mixture& m);

// A binary mixture in the units of `haff theory mixture`: species 2 is the reference, m_2 =
// mass2, sigma_2 = sigma2, and m_1 = mass_ratio m_2, sigma_1 = size_ratio sigma_2.
struct BinaryMixtureInputs {
  int d = 3;
  double n = 0.02;
  double mass_ratio = 1.0;  // m_1/m_2
  double size_ratio = 1.0;  // sigma_1/sigma_2
  double x1 = 0.5;          // mole fraction of species 1
  double r11 = 1.0, r22 = 1.0, r12 = 1.0;
  double mass2 = 1.0;
  double sigma2 = 1.0;
};
Mixture binary_mixture(const BinaryMixtureInputs& in);  // validated

double packing_fraction(const Mixture& m);
// chi_ij, row-major s x s (closed_form::mixture_contact_values).
std::vector<double> contact_values(const Mixture& m);
// sum_i x_i m_i.
double mean_mass(const Mixture& m);

// The partial cooling rates zeta_i per unit time at the partial temperatures T (all > 0), with
// the Sonine coefficients a (empty: Maxwellian level, a = 0). Linear in a.
std::vector<double> partial_cooling_rates(const Mixture& m, std::span<const double> T, std::span<const double> a = {});
// omega_ij, the collisions per unit time of one particle of species i with particles of species j,
// row-major s x s (n_i omega_ij = n_j omega_ji); Maxwellian:
// omega_ij = S_d n_j chi_ij sigma_ij^(d-1) sqrt((T_i/m_i + T_j/m_j)/(2 pi)).
std::vector<double> pair_collision_frequencies(const Mixture& m, std::span<const double> T,
                                               std::span<const double> a = {});
// The collision frequency omega_i = sum_j omega_ij of one particle of species i.
std::vector<double> collision_frequencies(const Mixture& m, std::span<const double> T, std::span<const double> a = {});
// d tau / dt = sum_i x_i omega_i with tau = 2 (collisions)/N, the collision clock of the mixture.
double collision_rate(const Mixture& m, std::span<const double> T, std::span<const double> a = {});
// The cooling rate of the mixture's temperature, zeta = sum_i x_i T_i zeta_i / sum_i x_i T_i.
double mixture_cooling_rate(const Mixture& m, std::span<const double> T, std::span<const double> a = {});

// The first Sonine coefficients a_i at the partial temperatures T: the fourth-moment balances of
// the HCS (R4_i = 2 (d+2)(1 + a_i) (T_i/m_i) R2_i) or of the white-noise state
// (R4_i = 2 (d+2) (T_i/m_i) R2_i), R2_i, R4_i the collisional rates of <v^2>_i and <v^4>_i,
// linearised in the a's and solved as a linear system.
std::vector<double> sonine_coefficients(const Mixture& m, std::span<const double> T, SonineState state);

// White noise on a mixture: every kick adds sqrt(A dt) xi s_i to each velocity component of a
// particle of species i (xi of variance s^2 per component), then the mass-weighted centre-of-mass
// velocity sum_k m_k v_k / sum_k m_k is removed from every particle. The two conventions:
//   force:    s_i = m_ref / m_i (the same random force on every particle), m_ref the reference
//             mass, by default the mean mass sum_i x_i m_i (one species: s = 1, today's kick);
//   velocity: s_i = 1 (the same velocity kick for every particle).
enum class NoiseScaling { force, velocity };
struct MixtureHeating {
  double amplitude = 0.0;                                       // A
  double noise_variance = closed_form::uniform_noise_variance;  // s^2 (uniform on [-1/2, 1/2])
  long long particles = 0;                                      // N; 0: thermodynamic limit
  NoiseScaling scaling = NoiseScaling::force;
  double reference_mass = 0.0;  // m_ref of the force convention; 0: the mean mass
};

// The reference mass the force convention uses (the given one, or the mean mass).
double noise_reference_mass(const Mixture& m, const MixtureHeating& h);

// Heating rates H_i = dT_i/dt of the kicks, with the momentum removal (M = N mean mass):
//   H_i = A s^2 [m_i s_i^2 (1 - 2 m_i/M) + m_i sum_k m_k^2 s_k^2 / M^2]
//   force:    A s^2 m_ref^2 [1/m_i - 2/M + N m_i/M^2]
//   velocity: A s^2 m_i [1 - 2 m_i/M + N <m^2>/M^2],   <m^2> = sum_l x_l m_l^2.
// One species: m A s^2 (1 - 1/N) in both (theory/heating.hpp). N = 0: the 1/N terms dropped.
std::vector<double> species_heating_rates(const Mixture& m, const MixtureHeating& h);

// The homogeneous cooling state: T_i/T, the a_i (0 at the Maxwellian level) and the cooling rate.
// approximation: maxwellian or linear (first Sonine); nonlinear is rejected.
struct MixtureCoolingState {
  std::vector<double> temperature_fractions;  // gamma_i = T_i / T, sum_i x_i gamma_i = 1
  std::vector<double> a2;
  double cooling_rate_t = 0.0;                  // zeta at T = 1 per unit time: dT/dt = -cooling_rate_t T^(3/2)
  double collision_rate_t = 0.0;                // d tau/dt at T = 1 (scales as sqrt(T))
  double cooling_rate_tau = 0.0;                // per collision: dT/dtau = -cooling_rate_tau T
  std::vector<double> collision_frequencies_t;  // omega_i at T = 1
};
MixtureCoolingState mixture_cooling_state(const Mixture& m,
                                          SonineApproximation approximation = SonineApproximation::maxwellian);

// The temperature ratios T_i / T_s (s the last species) of the white-noise steady state: they do
// not depend on A (zeta_i T_i is homogeneous of degree 3/2 in the temperatures, H_i constant), so
// they exist also for an elastic mixture, where they are 1 (the limit r -> 1).
std::vector<double> mixture_heated_ratios(const Mixture& m, const MixtureHeating& h,
                                          SonineApproximation approximation = SonineApproximation::maxwellian);

// Whether the white-noise steady state exists: A > 0 and some pair of species present
// (x_i, x_j > 0) collides inelastically; otherwise the gas warms forever.
bool mixture_has_steady_state(const Mixture& m, const MixtureHeating& h);

// The white-noise steady state: T_i with H_i = zeta_i T_i. Throws std::invalid_argument when it
// does not exist (mixture_has_steady_state).
struct MixtureSteadyState {
  std::vector<double> temperatures;  // T_i
  double temperature = 0.0;          // T = sum_i x_i T_i
  std::vector<double> a2;
  std::vector<double> heating_rates;          // H_i
  std::vector<double> collision_frequencies;  // omega_i at the steady state
  double collision_rate = 0.0;                // d tau/dt at the steady state
};
MixtureSteadyState mixture_steady_state(const Mixture& m, const MixtureHeating& h,
                                        SonineApproximation approximation = SonineApproximation::maxwellian);

// The tracer limit in closed form: species `tracer` at x = 0 in a host of the single other
// species of a binary mixture, at the Maxwellian level. With s = sqrt(1 + (T_t/m_t)/(T_h/m_h)),
// beta = mu_ht (1 + r_th) and k = sqrt(2) chi_hh sigma_h^(d-1) (1 - r_hh^2) / (2 beta chi_th
// sigma_th^(d-1)), zeta_t = zeta_h is the cubic (2 - beta) s^3 - k s^2 - 2 s + k = 0 and the heated
// balance zeta_t T_t / H_t = zeta_h T_h / H_h the cubic (2 - beta) s^3 - 2 s - k h = 0 with
// h = (H_t/H_h)(m_h/m_t); each has one root s > 1 (docs/theory.md). Returns T_t / T_h.
double tracer_temperature_ratio_hcs(const Mixture& m, std::size_t tracer);
double tracer_temperature_ratio_heated(const Mixture& m, std::size_t tracer, const MixtureHeating& h);

}  // namespace haff::theory
