// The hard-sphere kernel of the DSMC against kinetic theory (haff::theory): the Enskog collision
// frequency and pressure, relaxation to Maxwell-Boltzmann, the cooling rate and a2 of the
// homogeneous cooling state, and the elastic velocity autocorrelation. Fixed seeds; each tolerance
// is stated next to its check.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"
#include "md/observers/schedule.hpp"
#include "md/observers/velocity_autocorrelation.hpp"
#include "md/observers/velocity_moments.hpp"
#include "md/run/plan.hpp"
#include "md/stats/blocking.hpp"
#include "md/stats/running.hpp"
#include "tests/support/statistics.hpp"
#include "theory/collision_frequency.hpp"
#include "theory/second_sonine.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"

namespace haff::md::dsmc {
namespace {

using testing::ks_gaussian;

namespace th = haff::theory;
using stats::RunningStats;

template <int D>
Parameters gas_parameters(double n, double r, std::uint64_t seed) {
  Parameters p;
  p.number_density = n;
  p.chi = th::contact_value(th::Gas{D, n, 1.0, 1.0});
  p.restitution = r;
  p.seed = seed;
  return p;
}

template <int D>
Simulation<D, HardSphereKernel<D>> gas(std::size_t N, double n, double r, std::uint64_t seed,
                                       VelocityDistribution dist = VelocityDistribution::gaussian) {
  return Simulation<D, HardSphereKernel<D>>(draw_velocities<D>(N, dist, 1.0, 1.0, seed, 0),
                                            gas_parameters<D>(n, r, seed));
}

// --- collision frequency and pressure ------------------------------------------------------------

// Elastic equilibrium: the collision frequency per particle 2 dC / (N dt) and the collisional
// pressure from the virial, p/(nT) = 1 + virial/(d N T dt), in 20 blocks of tau = 10 after tau = 5.
// Theory: the Enskog frequency 2 pi^((d-1)/2)/Gamma(d/2) chi n sigma^(d-1) sqrt(T/m) (a2 = 0 in
// equilibrium) and the Enskog equation of state 1 + 2^(d-1) phi chi (theory::compressibility_factor).
// In DSMC both hold exactly for the Maxwellian up to O(1/N) finite-size corrections of <|g|> on
// the energy shell (below 1e-4 at N = 2e4), so the tolerance is 4 standard errors of the block
// mean alone; blocks of 10 collisions per particle are far longer than the ~1 collision
// correlation time, and their spread gives the error.
template <int D>
void check_equilibrium(double phi, std::uint64_t seed) {
  const std::size_t N = 20000;
  const double n = phi / (D == 3 ? std::numbers::pi / 6.0 : std::numbers::pi / 4.0);
  const th::Gas g{D, n, 1.0, 1.0};
  auto sim = gas<D>(N, n, 1.0, seed);
  sim.run(StopCondition::at_tau(5));
  sim.reset_clock();
  const double T = sim.view().temperature();
  RunningStats freq, pressure;
  double t0 = 0, c0 = 0, w0 = 0;
  for (int b = 1; b <= 20; ++b) {
    sim.run(StopCondition::at_tau(10.0 * b));
    const double dt = sim.time() - t0;
    const double dc = static_cast<double>(sim.counters().collisions) - c0;
    const double dw = sim.counters().virial - w0;
    freq.add(2.0 * dc / (static_cast<double>(N) * dt) / th::collision_frequency_maxwellian(g, T));
    pressure.add((1.0 + dw / (D * static_cast<double>(N) * T * dt)) / th::compressibility_factor(D, phi, 1.0));
    t0 = sim.time();
    c0 = static_cast<double>(sim.counters().collisions);
    w0 = sim.counters().virial;
  }
  std::printf("d = %d phi = %.2f chi = %.5f: omega/omega_Enskog = %.5f +- %.5f, Z/Z_Enskog = %.5f +- %.5f\n", D, phi,
              th::contact_value(g), freq.mean(), freq.error(), pressure.mean(), pressure.error());
  EXPECT_NEAR(freq.mean(), 1.0, 4.0 * freq.error()) << "collision frequency, d = " << D << " phi = " << phi;
  EXPECT_NEAR(pressure.mean(), 1.0, 4.0 * pressure.error()) << "pressure, d = " << D << " phi = " << phi;
  EXPECT_NEAR(sim.view().temperature() / T, 1.0, 1e-10);
}

TEST(HardSpheres, ElasticCollisionFrequencyAndPressureAreEnskogs3D) {
  check_equilibrium<3>(0.1, 301);
}
TEST(HardSpheres, ElasticCollisionFrequencyAndPressureAreEnskogs2D) {
  check_equilibrium<2>(0.1, 302);
}

// --- relaxation to Maxwell-Boltzmann ----------------------------------------------------------------

// From uniformly distributed components (rejected by the test, p < 1e-10) elastic collisions lead
// to Maxwell-Boltzmann: after tau = 10 the pooled components pass a Kolmogorov-Smirnov test against
// a Gaussian of variance T at the 1% level, and a2 (-0.24 at the start in 3D, -0.33 in 2D) is zero
// within 4 standard errors of a Maxwellian sample, sqrt(8/(d(d+2)) / N) (delta method; 0.0046 at
// N = 2e4 in 3D).
template <int D>
void check_relaxation() {
  const std::size_t N = 20000;
  auto sim = gas<D>(N, 0.05, 1.0, 41, VelocityDistribution::uniform);
  const double T = sim.view().temperature();
  EXPECT_LT(ks_gaussian<D>(sim.view(), T), 1e-10);
  const double a2_start = velocity_moments<D>(sim.view())[2];
  sim.run(StopCondition::at_tau(10));
  const double p = ks_gaussian<D>(sim.view(), T);
  const double a2 = velocity_moments<D>(sim.view())[2];
  const double se = std::sqrt(8.0 / (D * (D + 2.0)) / static_cast<double>(N));
  std::printf("d = %d: KS p-value after tau = 10: %.4f; a2 %.4f -> %.5f (+- %.4f)\n", D, p, a2_start, a2, se);
  EXPECT_GT(p, 0.01);
  EXPECT_NEAR(a2, 0.0, 4.0 * se);
}

TEST(HardSpheres, ElasticCollisionsRelaxToMaxwellBoltzmann) {
  check_relaxation<3>();
  check_relaxation<2>();
}

// --- the homogeneous cooling state -------------------------------------------------------------------

struct CoolingMeasurement {
  double a2, a2_se;      // time average over the scaling regime, blocking error
  double rate, rate_se;  // -d ln T / d tau, from the energy loss per collision
};

// Free cooling from a Maxwellian; after tau_relax the distribution has reached its scaling form and
// a2 is sampled every tau_sample. The cooling rate per collision, eps_tau/d, is measured without
// fitting from the exact energy bookkeeping: each sample interval gives ln(T_k / T_{k+1}) / dtau.
template <int D>
CoolingMeasurement measure_cooling(double r, std::size_t N, double tau_relax, double tau_span, std::uint64_t seed) {
  auto sim = gas<D>(N, 0.02, r, seed);
  sim.run(StopCondition::at_tau(tau_relax));
  sim.reset_clock();
  const double tau_sample = 1.0;
  const auto points = static_cast<std::size_t>(tau_span / tau_sample);
  const auto grid = SampleSchedule::linear(Clock::tau, 0.0, tau_sample, points).points();
  VelocityMomentsRecorder<D> obs(Clock::tau, grid);
  sim.add_observer(obs);
  sim.run(StopCondition::at_tau(tau_span));
  std::vector<double> a2, rate;
  // The exact tau of each sample, 2 C / N with C = ceil(tau N / 2) (md/common/observer.hpp).
  auto exact_tau = [&](std::size_t k) {
    return 2.0 * static_cast<double>(run::collisions_at_tau(grid[k], static_cast<std::int64_t>(N))) /
           static_cast<double>(N);
  };
  for (std::size_t k = 0; k < obs.samples_taken(); ++k) {
    a2.push_back(obs.at(k)[2]);
    if (k > 0) rate.push_back(std::log(obs.at(k - 1)[0] / obs.at(k)[0]) / (exact_tau(k) - exact_tau(k - 1)));
  }
  const auto ba = stats::blocking_analysis(a2);
  const auto br = stats::blocking_analysis(rate);
  return {ba.mean, ba.error(), br.mean, br.error()};
}

// a2 of the cooling state and the cooling rate per collision against the first Sonine theory.
// The rate, -d ln T/d tau = eps_tau / d with eps_tau = eps (1 + 3 a2/16)/(1 - a2/16), depends on a2
// only through factors 1 + O(a2): evaluated with the measured a2 it must agree within 4 standard
// errors plus the error of the first-Sonine factors themselves, bounded by their second-order
// terms, (9/1024 + 15/1024) a2^2 < 5e-6 here (docs/theory.md, section 1 and 4).
// a2 against van Noije & Ernst [Granular Matter 1, 57 (1998)], the first Sonine approximation.
// It truncates the Sonine expansion of the distribution, and a3 is of the same order as a2
// [Brilliantov & Poeschel, EPL 74, 424 (2006)]. The model error allowed is twice the change of a2
// from the first to the second Sonine approximation (theory::second_sonine), i.e. the truncation
// error is assumed to fall at least by half from one order to the next; against the second Sonine
// a2 itself, once that change. Tolerances: 4 standard errors (blocking) plus the model error. The
// measured deviations are reported here and, from long runs, in docs/dsmc.md.
template <int D>
void check_cooling_state(double r, std::uint64_t seed) {
  const CoolingMeasurement m = measure_cooling<D>(r, 20000, 20.0, 400.0, seed);
  const double a2_vne = th::a2_linear(D, r, th::SonineState::homogeneous_cooling);
  const double a2_bp = th::a2_nonlinear(D, r, th::SonineState::homogeneous_cooling);
  const double a2_second = th::second_sonine(D, r, th::SonineState::homogeneous_cooling).a2;
  const double first_correction = std::abs(a2_second - a2_vne);
  const double eps = 1.0 - r * r;
  const double rate_theory = eps * (1.0 + 3.0 * m.a2 / 16.0) / (1.0 - m.a2 / 16.0) / D;
  std::printf(
      "d = %d r = %.2f: a2 = %.5f +- %.5f (VNE %.5f, BP %.5f, second Sonine %.5f; DSMC/VNE - 1 = %+.3f +- %.3f); "
      "-dlnT/dtau = %.6f +- %.6f (Sonine with measured a2: %.6f)\n",
      D, r, m.a2, m.a2_se, a2_vne, a2_bp, a2_second, m.a2 / a2_vne - 1.0, m.a2_se / std::abs(a2_vne), m.rate, m.rate_se,
      rate_theory);
  EXPECT_NEAR(m.a2, a2_vne, 4.0 * m.a2_se + 2.0 * first_correction) << "a2 vs VNE, d = " << D << " r = " << r;
  EXPECT_NEAR(m.a2, a2_second, 4.0 * m.a2_se + first_correction) << "a2 vs second Sonine, d = " << D << " r = " << r;
  EXPECT_NEAR(m.rate, rate_theory, 4.0 * m.rate_se + 5e-6) << "cooling rate, d = " << D << " r = " << r;
}

TEST(HardSpheres, CoolingStateA2AndCoolingRate3D) {
  check_cooling_state<3>(0.8, 501);
}
TEST(HardSpheres, CoolingStateA2AndCoolingRate2D) {
  check_cooling_state<2>(0.8, 502);
}

// --- elastic velocity autocorrelation -----------------------------------------------------------------

// C(tau_w, tau) for elastic hard spheres from 40 waiting times 10 apart in one run of N = 2e4
// (10 collisions per particle decorrelate the velocities to e^-7 and less).
// Initial slope: d ln C/d tau at tau -> tau_w is exactly -nu_D/omega = -(1 + r)/d for a Maxwellian
// (docs/theory.md, section 6): -2/3 in 3D, -1 in 2D, up to O(1/N). It is estimated by the chord
// over the first lag, -ln C(0.1)/0.1, whose curvature bias is (1/2) |c2| 0.1 with c2 the second
// derivative of ln C (|c2| < 0.03 per collision^2 from the rates measured here), so below 0.002;
// the tolerance is 4 standard errors plus that.
// Later lags: the decay slows, since the velocity of a tagged particle does not relax
// exponentially beyond the first Chapman-Enskog (Sonine) approximation. The local rate over lags
// 1-3 is measured; the check is that the slow-down, (initial rate) - (later rate), paired per
// waiting time, is positive and below 10% of the initial rate. About 2.5% (3D) and 4% (2D) are
// expected from longer runs (docs/dsmc.md), 4-6 standard errors of this test.
template <int D>
void check_autocorrelation(std::uint64_t seed) {
  const std::size_t N = 20000;
  auto sim = gas<D>(N, 0.02, 1.0, seed);
  sim.run(StopCondition::at_tau(5));
  sim.reset_clock();
  const std::vector<double> lags{0.1, 0.5, 1.0, 2.0, 3.0};
  std::vector<RunningStats> lnC(lags.size());
  RunningStats initial, later, slowdown;
  // The exact lag of each sample, 2 (C(w + lag) - C(w)) / N (md/common/observer.hpp).
  auto exact_lag = [&](double w, double lag) {
    const auto n = static_cast<std::int64_t>(N);
    return 2.0 * static_cast<double>(run::collisions_at_tau(w + lag, n) - run::collisions_at_tau(w, n)) /
           static_cast<double>(N);
  };
  for (int w = 0; w < 40; ++w) {
    const double tw = 10.0 * w;
    VelocityAutocorrelationRecorder<D> obs(Clock::tau, {tw}, lags);
    sim.clear_observers();
    sim.add_observer(obs);
    sim.run(StopCondition::at_tau(tw + lags.back()));
    // Cbar = C(w, w + lag) / C(w, w), the normalised series.
    auto cbar = [&](std::size_t k) { return obs.at(0, k)[1]; };
    for (std::size_t k = 0; k < lags.size(); ++k) lnC[k].add(std::log(cbar(k)));
    const double g0 = -std::log(cbar(0)) / exact_lag(tw, lags[0]);
    const double g1 = -std::log(cbar(4) / cbar(2)) / (exact_lag(tw, lags[4]) - exact_lag(tw, lags[2]));
    initial.add(g0);
    later.add(g1);
    slowdown.add(g0 - g1);
    sim.run(StopCondition::at_tau(10.0 * (w + 1)));
  }
  const double gamma0 = 2.0 / D;  // (1 + r)/d, r = 1
  std::printf(
      "d = %d elastic: initial rate %.4f +- %.4f (theory %.4f); rate over lags 1-3: %.4f +- %.4f; slow-down %.4f "
      "+- %.4f (%.1f%%)\n",
      D, initial.mean(), initial.error(), gamma0, later.mean(), later.error(), slowdown.mean(), slowdown.error(),
      100.0 * slowdown.mean() / gamma0);
  for (std::size_t k = 0; k < lags.size(); ++k)
    std::printf("   lag %.1f: -ln C/lag = %.4f +- %.4f\n", lags[k], -lnC[k].mean() / lags[k], lnC[k].error() / lags[k]);
  EXPECT_NEAR(initial.mean(), gamma0, 4.0 * initial.error() + 0.002);
  EXPECT_GT(slowdown.mean(), 0.0);
  EXPECT_LT(slowdown.mean(), 0.1 * gamma0);
}

TEST(HardSpheres, ElasticAutocorrelationDecay3D) {
  check_autocorrelation<3>(601);
}
TEST(HardSpheres, ElasticAutocorrelationDecay2D) {
  check_autocorrelation<2>(602);
}

}  // namespace
}  // namespace haff::md::dsmc
