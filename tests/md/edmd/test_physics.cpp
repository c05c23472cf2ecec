// Statistical physics checks of the engine against closed forms (fixed seeds; tolerances stated
// next to each check). The closed forms are written here, with their sources, so that md/ and its
// tests stay independent of theory/.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "md/observers/temperature.hpp"
#include "tests/support/engine_test_support.hpp"
#include "tests/support/statistics.hpp"

namespace haff::md {
namespace {

using testing::ks_gaussian;
using testing::mean_and_se;
using testing::Stats;

// Contact value of the pair correlation: Carnahan & Starling, J. Chem. Phys. 51, 635 (1969) in
// 3D; Henderson, Mol. Phys. 30, 971 (1975) in 2D.
template <int D>
double chi(double phi) {
  if constexpr (D == 3) return (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3);
  return (1.0 - 7.0 * phi / 16.0) / std::pow(1.0 - phi, 2);
}
// Enskog collision frequency per particle for a Maxwellian at temperature T (m = sigma = 1):
// omega = 2 pi^((d-1)/2) / Gamma(d/2) chi n sigma^(d-1) sqrt(T/m) [Chapman & Cowling, The
// Mathematical Theory of Non-uniform Gases, CUP 1970, ch. 16]; 4 sqrt(pi) chi n sqrt(T) in 3D.
template <int D>
double enskog_frequency(double n, double phi, double T) {
  const double prefactor = D == 3 ? 4.0 * std::sqrt(std::numbers::pi) : 2.0 * std::sqrt(std::numbers::pi);
  return prefactor * chi<D>(phi) * n * std::sqrt(T);
}

// Elastic equilibrium at packing fraction phi: collision frequency (Enskog) and the virial
// pressure p / (n T) = 1 + 2^(d-1) phi chi (Carnahan-Starling in 3D, Henderson in 2D), both
// measured in 20 consecutive blocks of tau = 10 after equilibrating to tau = 20. Blocks of 10
// collisions per particle are far longer than the velocity correlation time (~1 collision), so
// they are independent to a good approximation and their spread gives the standard error. The
// tolerance is 3 standard errors plus 1%: the stated accuracy of the contact values at phi = 0.3
// (CS and Henderson agree with simulations to better than 1%) and the O(1/N) finite-size effects.
template <int D>
void check_equilibrium(double phi, std::size_t n_particles, std::uint64_t seed) {
  const double n = number_density_for_packing_fraction<D>(phi, 1.0);
  const Placement placement = phi > 0.2 ? Placement::lattice : Placement::random;
  Engine<D, ConstantRestitution> e(make_initial_state<D>(n_particles, n, placement, 1.0, seed),
                                   ConstantRestitution(1.0));
  e.run(StopCondition::at_tau(20));
  e.reset_clock();
  const double T = e.view().temperature();
  std::vector<double> freq, pressure;
  double t0 = 0, c0 = 0, w0 = 0;
  for (int b = 1; b <= 20; ++b) {
    e.run(StopCondition::at_tau(10.0 * b));
    const double dt = e.time() - t0;
    const double dc = static_cast<double>(e.counters().collisions) - c0;
    const double dw = e.counters().virial - w0;
    freq.push_back(2.0 * dc / (static_cast<double>(n_particles) * dt) / enskog_frequency<D>(n, phi, T));
    const double z_cs = 1.0 + std::pow(2.0, D - 1) * phi * chi<D>(phi);
    pressure.push_back((1.0 + dw / (D * static_cast<double>(n_particles) * T * dt)) / z_cs);
    t0 = e.time();
    c0 = static_cast<double>(e.counters().collisions);
    w0 = e.counters().virial;
  }
  const Stats f = mean_and_se(freq), p = mean_and_se(pressure);
  std::printf("d = %d phi = %.2f: omega/omega_Enskog = %.5f +- %.5f, Z/Z_EOS = %.5f +- %.5f\n", D, phi, f.mean, f.se,
              p.mean, p.se);
  EXPECT_NEAR(f.mean, 1.0, 3.0 * f.se + 0.01)
      << "collision frequency / Enskog at phi = " << phi << " (d = " << D << ")";
  EXPECT_NEAR(p.mean, 1.0, 3.0 * p.se + 0.01)
      << "pressure / equation of state at phi = " << phi << " (d = " << D << ")";
  EXPECT_NEAR(e.view().temperature() / T, 1.0, 1e-10);
}

TEST(ElasticEquilibrium, Enskog3DPhi001) {
  check_equilibrium<3>(0.01, 2000, 101);
}
TEST(ElasticEquilibrium, Enskog3DPhi01) {
  check_equilibrium<3>(0.1, 2000, 102);
}
TEST(ElasticEquilibrium, Enskog3DPhi03) {
  check_equilibrium<3>(0.3, 2000, 103);
}
TEST(ElasticEquilibrium, Enskog2DPhi001) {
  check_equilibrium<2>(0.01, 2000, 104);
}
TEST(ElasticEquilibrium, Enskog2DPhi01) {
  check_equilibrium<2>(0.1, 2000, 105);
}
TEST(ElasticEquilibrium, Enskog2DPhi03) {
  check_equilibrium<2>(0.3, 2000, 106);
}

// Start from uniformly distributed components (which the test rejects, p < 1e-10), run elastic
// collisions to tau = 10: the components must then pass a Kolmogorov-Smirnov test against the
// Maxwell-Boltzmann (Gaussian, variance T) distribution at the 1% level. With a fixed seed this is
// deterministic; a wrong collision rule (e.g. one that does not conserve energy or isotropy) fails.
TEST(ElasticEquilibrium, VelocitiesBecomeMaxwellBoltzmann) {
  Engine<3, ConstantRestitution> e(
      make_initial_state<3>(3000, 0.05, Placement::random, 1.0, 31, 0, VelocityDistribution::uniform),
      ConstantRestitution(1.0));
  const double T = e.view().temperature();
  EXPECT_LT(ks_gaussian(e.view(), T), 1e-10);
  e.run(StopCondition::at_tau(10));
  const double p = ks_gaussian(e.view(), T);
  std::printf("Kolmogorov-Smirnov p-value after tau = 10: %.4f\n", p);
  EXPECT_GT(p, 0.01);
}

// Homogeneous cooling state, a2 from van Noije & Ernst, Granular Matter 1, 57 (1998), Eq. (24)
// with the first Sonine approximation.
double a2_hcs(double r, int d) {
  return 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) / (9.0 + 24.0 * d - r * (41.0 - 8.0 * d) + 30.0 * r * r * (1.0 - r));
}

// Free cooling in a box much smaller than the critical length of the shear instability
// (L ~ 46 sigma here; L_c is 200-400 sigma at n = 0.02 for r = 0.8-0.95): T(tau) decays as
// exp(-eps_tau tau / d), eps_tau = eps (1 + 3 a2/16)/(1 - a2/16), eps = 1 - r^2 (tau counts the
// actual collisions, hence the second factor; see the haff formula sheet). ln T is fitted
// linearly over tau in [5, 40] (after a2 has relaxed from the Maxwellian start) in 8 independent
// realisations; the tolerance is 3 standard errors of their mean.
TEST(FreeCooling, HomogeneousCoolingRateInTheCollisionClock) {
  const double r = 0.9;
  const int d = 3;
  const double a2 = a2_hcs(r, d);
  const double eps = 1.0 - r * r;
  const double eps_tau = eps * (1.0 + 3.0 * a2 / 16.0) / (1.0 - a2 / 16.0);
  std::vector<double> slopes;
  for (std::uint64_t real = 0; real < 8; ++real) {
    Engine<3, ConstantRestitution> e(make_initial_state<3>(2000, 0.02, Placement::random, 1.0, 77, real),
                                     ConstantRestitution(1.0));
    e.run(StopCondition::at_tau(5));
    e.reset_clock();
    e.rule().set_restitution(r);
    TemperatureObserver<3> obs(SampleSchedule::linear(Clock::tau, 5.0, 0.5, 70));
    e.add_observer(obs);
    e.run(StopCondition::at_tau(40));
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double m = static_cast<double>(obs.samples().size());
    for (const auto& s : obs.samples()) {
      const double y = std::log(s.temperature);
      sx += s.tau;
      sy += y;
      sxx += s.tau * s.tau;
      sxy += s.tau * y;
    }
    slopes.push_back((m * sxy - sx * sy) / (m * sxx - sx * sx));
  }
  const Stats s = mean_and_se(slopes);
  std::printf("d ln T / d tau = %.6f +- %.6f; theory -eps_tau/d = %.6f (without Sonine: %.6f)\n", s.mean, s.se,
              -eps_tau / d, -eps / d);
  EXPECT_NEAR(s.mean, -eps_tau / d, 3.0 * s.se) << "standard error " << s.se;
  // The statistical error must be small enough for the check to mean something (< 2% of the rate).
  EXPECT_LT(s.se, 0.02 * eps_tau / d);
}

}  // namespace
}  // namespace haff::md
