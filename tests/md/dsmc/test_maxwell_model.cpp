// The inelastic Maxwell model in DSMC against its exact results [Ben-Naim & Krapivsky, Phys. Rev.
// E 66, 011309 (2002)], here in their exact finite-N form.
//
// With pair rates independent of g and n uniform on the sphere, <(g.n)^2> = g^2/d. For N particles
// with zero total momentum, summed over the N(N-1) ordered pairs, sum (v_i - v_j)^2 = 2N sum v_i^2,
// so one collision changes the temperature on average by
//     E[T' | state] = T (1 - eps/(d (N - 1))),   eps = 1 - r^2,
// and, with S(C) = sum_i v_i(C_w) . v_i(C) and E[Delta v_i] = -(1 + r)/(2d) (v_i - v_j),
//     E[S' | state] = S (1 - (1 + r)/(d (N - 1))).
// Both are linear, so E[T(C)] = T0 rho_T^C and E[S(C)] = E[S(C_w)] rho_C^(C - C_w) exactly, for any
// N; with tau = 2C/N they become T0 exp(-eps tau/(2d)) and exp(-(1 + r)(tau - tau_w)/(2d)) as
// N -> infinity, the Ben-Naim-Krapivsky laws (errata of the seed paper: the rate is (1 + r), not
// (1 + eps), and the sign negative). The candidate times form a Poisson process of rate N omega/2,
// so the time of the C-th collision has mean 2C/(N omega) and variance 4C/(N omega)^2.
//
// Each check averages R independent realisations of a per-realisation statistic whose expectation
// is known exactly; the tolerance is 4 standard errors of the mean (two-sided false-alarm rate
// 6e-5 per check, fixed seeds make the outcome deterministic).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"
#include "md/observers/velocity_autocorrelation.hpp"
#include "md/observers/velocity_moments.hpp"
#include "md/run/plan.hpp"
#include "md/stats/running.hpp"

namespace haff::md::dsmc {
namespace {

using stats::RunningStats;

template <int D>
void check_maxwell_model(double r, std::size_t n, int realisations) {
  const double eps = 1.0 - r * r;
  const double omega = 0.8;
  const std::vector<double> taus{1.0, 2.0, 4.0, 8.0};
  const double tau_w = 2.0;
  const std::vector<double> lags{0.5, 1.0, 2.0, 4.0};
  std::vector<RunningStats> zT(taus.size()), zC(lags.size()), zt(taus.size());
  std::vector<double> decay_T(taus.size()), decay_C(lags.size());
  for (int k = 0; k < realisations; ++k) {
    Parameters p;
    p.restitution = r;
    p.maxwell_frequency = omega;
    p.seed = 2024;
    p.realisation = static_cast<std::uint64_t>(k);
    Simulation<D, MaxwellKernel<D>> sim(
        draw_velocities<D>(n, VelocityDistribution::gaussian, 1.0, 1.0, 77, static_cast<std::uint64_t>(k)), p);
    // The shared recorders of md/observers/: moments on the tau grid, C(tau_w, tau_w + lag) with
    // lag 0 first for C(tau_w, tau_w).
    VelocityMomentsRecorder<D> T_obs(Clock::tau, taus);
    std::vector<double> lags0{0.0};
    lags0.insert(lags0.end(), lags.begin(), lags.end());
    VelocityAutocorrelationRecorder<D> C_obs(Clock::tau, {tau_w}, lags0);
    sim.add_observer(T_obs);
    sim.add_observer(C_obs);
    sim.run(StopCondition::at_tau(taus.back()));
    const double rho_T = 1.0 - eps / (D * (static_cast<double>(n) - 1.0));
    const double rho_C = 1.0 - (1.0 + r) / (D * (static_cast<double>(n) - 1.0));
    const auto N = static_cast<std::int64_t>(n);
    const std::vector<double> times = T_obs.records()[0].other_clock;  // t at each tau sample
    for (std::size_t m = 0; m < taus.size(); ++m) {
      // A tau sample is taken right after collision C = ceil(tau N / 2).
      const double c = static_cast<double>(run::collisions_at_tau(taus[m], N));
      const double expected = std::pow(rho_T, c);
      zT[m].add(T_obs.at(m)[0] / D - expected);  // T = <c^2>/d; T0 = 1 exactly (draw_velocities)
      decay_T[m] = expected;
      // Time of the C-th collision: mean 2C/(N omega); scaled by its own standard deviation.
      zt[m].add((times[m] - 2.0 * c / (static_cast<double>(n) * omega)) / (2.0 * std::sqrt(c) / (n * omega)));
    }
    // S = N C with zero total momentum (the centre-of-mass frame is the lab frame).
    const double S_w = static_cast<double>(n) * C_obs.at(0, 0)[0];
    for (std::size_t m = 0; m < lags.size(); ++m) {
      const double dc =
          static_cast<double>(run::collisions_at_tau(tau_w + lags[m], N) - run::collisions_at_tau(tau_w, N));
      const double factor = std::pow(rho_C, dc);
      zC[m].add(static_cast<double>(n) * C_obs.at(0, m + 1)[0] - factor * S_w);
      decay_C[m] = factor;
    }
  }
  for (std::size_t m = 0; m < taus.size(); ++m) {
    std::printf(
        "d = %d r = %.2f tau = %.1f: <T> - T0 rho^C = %+.2e +- %.1e (T0 rho^C = %.6f, N -> inf %.6f); "
        "t: %+.2f +- %.2f sd\n",
        D, r, taus[m], zT[m].mean(), zT[m].error(), decay_T[m], std::exp(-eps * taus[m] / (2.0 * D)), zt[m].mean(),
        zt[m].error());
    EXPECT_NEAR(zT[m].mean(), 0.0, 4.0 * zT[m].error()) << "T at tau = " << taus[m];
    // The scaled time deviations have unit variance: their mean is within 4/sqrt(R).
    EXPECT_NEAR(zt[m].mean(), 0.0, 4.0 / std::sqrt(static_cast<double>(realisations))) << "t at tau = " << taus[m];
  }
  for (std::size_t m = 0; m < lags.size(); ++m) {
    std::printf("d = %d r = %.2f lag = %.1f: <S> - rho^dC <S_w> = %+.2e +- %.1e (rho^dC = %.6f, N -> inf %.6f)\n", D, r,
                lags[m], zC[m].mean(), zC[m].error(), decay_C[m], std::exp(-(1.0 + r) * lags[m] / (2.0 * D)));
    EXPECT_NEAR(zC[m].mean(), 0.0, 4.0 * zC[m].error()) << "C at lag " << lags[m];
  }
}

TEST(MaxwellModel, TemperatureAndAutocorrelationDecayExactly3D) {
  check_maxwell_model<3>(0.5, 1000, 200);
}
TEST(MaxwellModel, TemperatureAndAutocorrelationDecayExactly2D) {
  check_maxwell_model<2>(0.8, 1000, 200);
}

// The scaling state of the cooling Maxwell model is not Maxwellian: its kurtosis follows exactly
// from the closed fourth-moment equation. Per collision of particle 1 with a random partner,
// E[d<v^2>] = -(eps/(2d)) <v^2> and
//   E[d<v^4>] = (2/d)[(f^2 - 2f) <v^4> + f^2 <v^2>^2]
//             + [(12f^2 - 12f^3 + 6f^4) <v^4> + (4f^2 - 12f^3 + 6f^4)(1 + 2/d) <v^2>^2] / (d(d+2)),
// f = (1 + r)/2 (angular averages over n uniform on the sphere, partner independent and isotropic);
// a constant <v^4>/<v^2>^2 then gives a2 = 6(1 - r)^2 / (4d - 7 + 3r(2 - r)) (derived in
// docs/dsmc.md; A. Santos, Physica A 321, 442 (2003) finds the same). 3D, r = 0.5: 0.2069.
// The same equation relaxes x = <v^4>/<v^2>^2 at the rate
//   [4(d + 2)(1 + r)^2 - 3r^4 - 6r^2 - 24r - 15] / (8d(d + 2)) per collision (0.136 here),
// so from a Maxwellian (a2 = 0) a2 is within 2.3e-4 of its limit at tau = 50. Measured: a2
// averaged over tau = 50-90 in 8 runs of N = 5e4; tolerance 4 standard errors of the mean of the
// 8 run averages, plus that transient and the finite-N bias, O(1/N) relative (< 1e-4).
TEST(MaxwellModel, ScalingStateKurtosisIsExact) {
  constexpr int D = 3;
  const double r = 0.5;
  const double exact = 6.0 * (1.0 - r) * (1.0 - r) / (4.0 * D - 7.0 + 3.0 * r * (2.0 - r));
  RunningStats runs;
  for (int k = 0; k < 8; ++k) {
    Parameters p;
    p.restitution = r;
    p.maxwell_frequency = 1.0;
    p.seed = 31;
    p.realisation = static_cast<std::uint64_t>(k);
    Simulation<D, MaxwellKernel<D>> sim(
        draw_velocities<D>(50000, VelocityDistribution::gaussian, 1.0, 1.0, 32, static_cast<std::uint64_t>(k)), p);
    std::vector<double> taus;
    for (int t = 50; t <= 90; ++t) taus.push_back(t);
    VelocityMomentsRecorder<D> obs(Clock::tau, taus);
    sim.add_observer(obs);
    sim.run(StopCondition::at_tau(taus.back()));
    std::vector<double> a2;
    for (std::size_t m = 0; m < obs.samples_taken(); ++m) a2.push_back(obs.at(m)[2]);
    double mean = 0.0;
    for (double x : a2) mean += x / static_cast<double>(a2.size());
    runs.add(mean);
  }
  std::printf("d = 3 r = 0.5 Maxwell scaling state: a2 = %.4f +- %.4f (exact %.4f)\n", runs.mean(), runs.error(),
              exact);
  EXPECT_NEAR(runs.mean(), exact, 4.0 * runs.error() + 2.3e-4 + 1e-4 * exact);
}

}  // namespace
}  // namespace haff::md::dsmc
