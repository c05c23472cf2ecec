// DSMC through the run driver: system.solver = "dsmc" in a configuration runs md::run's ensemble
// (the same protocol, recorders, tables and result file as the engine), and what it records is
// physically right.
//
// Maxwell kernel (Ben-Naim & Krapivsky, Phys. Rev. E 66, 011309 (2002)): the elastic
// equilibration conserves the energy, so production starts at T0 = 1, and for N particles the
// expectations are exact (tests/md/dsmc/test_maxwell_model.cpp derives them):
//   E[T] = rho_T^C,  rho_T = 1 - eps/(d (N - 1)),  eps = 1 - r^2,
//   E[Cbar(w, w + lag)] = rho_C^dC,  rho_C = 1 - (1 + r)/(d (N - 1)),
// C = ceil(tau N / 2) the collision count at a tau sample, dC = C(w + lag) - C(w); the collision
// frequency per particle is omega, so E[t(tau)] = 2 C/(N omega). Each is checked on the ensemble
// mean within 4 of its standard errors (over realisations) plus 1e-12 for round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "md/config/load.hpp"
#include "md/io/h5md.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/output.hpp"
#include "md/run/plan.hpp"
#include "md/thermostats/defaults.hpp"
#include "tests/md/io/scratch_dir.hpp"
#include "tests/support/resume_test_support.hpp"

namespace haff::md::run {
namespace {

const char* maxwell_toml = R"(
[system]
d = 3
N = 2000
n = 0.02
seed = 5
solver = "dsmc"
[dsmc]
kernel = "maxwell"
maxwell_frequency = 0.5
[equilibration]
tau = 3.0
[production]
r = 0.6
tau_max = 6.0
[sampling]
observables = ["time", "tau", "collisions", "temperature", "kinetic_energy", "collision_rate",
               "velocity_moments", "pressure"]
two_time = ["velocity_autocorrelation"]
tau_w = [0.0, 2.0]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 7
[sampling.lag]
spacing = "linear"
start = 0.0
stop = 4.0
points = 5
[sampling.histogram]
tau = [0.0, 6.0]
bins = 20
[ensemble]
realisations = 12
threads = 2
[checkpoint]
interval = 0.0
)";

using testing::series;

TEST(DsmcRun, MaxwellEnsembleRecordsTheExactDecays) {
  const auto c = config::load_string(maxwell_toml, "maxwell.toml").config;
  const EnsembleRun run = run_ensemble(c);
  ASSERT_FALSE(run.interrupted);
  EXPECT_EQ(run.results.realisations().size(), 12u);
  const double r = 0.6, eps = 1.0 - r * r, omega = 0.5;
  const std::int64_t N = 2000;
  const double rho_T = 1.0 - eps / (3.0 * (N - 1.0)), rho_C = 1.0 - (1.0 + r) / (3.0 * (N - 1.0));

  const auto T = series(run.results, "temperature").values.summarise();
  const auto t = series(run.results, "time").values.summarise();
  const auto tau = series(run.results, "tau").values.summarise();
  const auto rate = series(run.results, "collision_rate").values.summarise();
  const auto ke = series(run.results, "kinetic_energy").values.summarise();
  const auto grid = series(run.results, "temperature").grid;
  ASSERT_EQ(T.mean.size(), 7u);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::int64_t C = collisions_at_tau(grid[k], N);
    EXPECT_EQ(T.count[k], 12);
    EXPECT_NEAR(T.mean[k], std::pow(rho_T, static_cast<double>(C)), 4.0 * T.error[k] + 1e-12) << "tau " << grid[k];
    EXPECT_NEAR(t.mean[k], 2.0 * static_cast<double>(C) / (static_cast<double>(N) * omega), 4.0 * t.error[k] + 1e-12)
        << "tau " << grid[k];
    EXPECT_DOUBLE_EQ(tau.mean[k], 2.0 * static_cast<double>(C) / static_cast<double>(N));
    // Zero total momentum: the lab-frame kinetic energy is (d N / 2) T.
    EXPECT_NEAR(ke.mean[k], 1.5 * static_cast<double>(N) * T.mean[k], 1e-9 * ke.mean[k]);
    // The collision frequency per particle is omega whatever the velocities (after the first point).
    if (k > 0) {
      EXPECT_NEAR(rate.mean[k], omega, 4.0 * rate.error[k] + 1e-12) << "tau " << grid[k];
    }
  }

  const auto& vacf = run.results.dynamics.at(1);
  ASSERT_EQ(vacf.name, "velocity_autocorrelation_normalised");
  const auto Cbar = vacf.values.summarise();
  for (std::size_t w = 0; w < vacf.waiting.size(); ++w)
    for (std::size_t l = 0; l < vacf.lag.size(); ++l) {
      const std::size_t k = w * vacf.lag.size() + l;
      const double tw = vacf.waiting[w], lag = vacf.lag[l];
      const double dC = static_cast<double>(collisions_at_tau(tw + lag, N) - collisions_at_tau(tw, N));
      if (tw + lag > 6.0) {
        EXPECT_EQ(Cbar.count[k], 0) << "beyond the run: not sampled";
        continue;
      }
      EXPECT_NEAR(Cbar.mean[k], std::pow(rho_C, dC), 4.0 * Cbar.error[k] + 1e-12) << "w " << tw << " lag " << lag;
    }

  // Velocity moments and the histogram of the components: a normalised density, a2 small.
  const auto moments = series(run.results, "velocity_moments").values.summarise();
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_NEAR(moments.mean[3 * k], 3.0 * T.mean[k], 1e-9);  // <c^2> = d T / m
    EXPECT_LT(std::abs(moments.mean[3 * k + 2]), 0.1) << "a2 at tau " << grid[k];
  }
  const auto& histogram = series(run.results, "velocity_histogram/component");
  const auto h = histogram.values.summarise();
  const auto& edges = histogram.constants.at(0).second;
  for (std::size_t s = 0; s < 2; ++s) {
    double mass = 0.0;
    for (std::size_t b = 0; b < 20; ++b) mass += h.mean[20 * s + b] * (edges[b + 1] - edges[b]);
    EXPECT_NEAR(mass, 1.0, 1e-3) << "histogram " << s;  // within 5 thermal speeds: all but ~1e-6
  }
  // The collisional pressure is positive (Z > 1 for repulsive collisions).
  const auto p = series(run.results, "pressure").values.summarise();
  for (std::size_t k = 1; k < grid.size(); ++k) EXPECT_GT(p.mean[4 * k + 3], 1.0) << "Z at tau " << grid[k];
}

// Interrupted part-way (in equilibration and in production) and resumed from its checkpoint, a
// DSMC ensemble gives the uninterrupted results bit for bit, on any number of threads.
TEST(DsmcRun, InterruptedAndResumedEqualsUninterrupted) {
  io::test::ScratchDir dir;
  const auto c =
      config::load_string(maxwell_toml, "maxwell.toml",
                          {"ensemble.realisations=4", "dsmc.kernel=hard-sphere", "thermostat.kind=white_noise"})
          .config;
  RunOptions plain;
  plain.threads = 1;
  const EnsembleRun reference = run_ensemble(c, plain);
  const auto [saved, done] = testing::interrupt_and_resume(c, dir.path() / "dsmc.checkpoint", 500,
                                                           15000);  // inside the first two realisations
  EXPECT_TRUE(done.results == reference.results);
}

// A heated binary mixture (md/dsmc/simulation_mixture.hpp) interrupted and resumed gives the
// uninterrupted results bit for bit; its `temperature` is sum_s x_s T_s of `species_temperature`.
TEST(DsmcRun, MixtureInterruptedAndResumedEqualsUninterrupted) {
  io::test::ScratchDir dir;
  const char* mixture_toml = R"(
[system]
d = 3
N = 1000
solver = "dsmc"
[[system.species]]
name = "heavy"
mass = 4.0
sigma = 1.5
fraction = 0.3
[[system.species]]
name = "light"
mass = 1.0
sigma = 1.0
fraction = 0.7
[equilibration]
tau = 3.0
[production]
r = [[0.8, 0.85], [0.85, 0.9]]
tau_max = 6.0
[thermostat]
kind = "white_noise"
A = 0.01
noise_scaling = "velocity"
[sampling]
observables = ["time", "temperature", "species_temperature", "species_velocity_moments"]
tau_w = []
[sampling.tau]
spacing = "linear"
start = 0.0
points = 7
[ensemble]
realisations = 4
[checkpoint]
interval = 0.0
)";
  const auto c = config::load_string(mixture_toml, "mixture.toml").config;
  RunOptions plain;
  plain.threads = 1;
  const EnsembleRun reference = run_ensemble(c, plain);
  const auto [saved, done] = testing::interrupt_and_resume(c, dir.path() / "mixture.checkpoint", 500, 15000);
  EXPECT_TRUE(done.results == reference.results);
  const auto mean = series(reference.results, "temperature").values.summarise().mean;
  const auto species_mean = series(reference.results, "species_temperature").values.summarise().mean;
  ASSERT_EQ(species_mean.size(), 2 * mean.size());
  for (std::size_t k = 0; k < mean.size(); ++k)
    EXPECT_NEAR(mean[k], 0.3 * species_mean[2 * k] + 0.7 * species_mean[2 * k + 1], 1e-12 * mean[k]) << k;
}

// A heated hard-sphere DSMC ensemble writes the engine's result file: the same series, read back
// equal, the configuration (solver included) stored; and it heads for the steady state.
TEST(DsmcRun, HeatedHardSphereEnsembleWritesTheResultFile) {
  io::test::ScratchDir dir;
  const auto c = config::load_string(R"(
[system]
N = 2000
seed = 2
solver = "dsmc"
[initial]
T0 = 0.1
[equilibration]
tau = 2.0
[production]
r = 0.8
tau_max = 10.0
[thermostat]
kind = "white_noise_poisson"
A = 0.001
[sampling]
observables = ["time", "temperature", "collision_rate", "velocity_moments"]
tau_w = [5.0]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 11
[ensemble]
realisations = 4
[checkpoint]
interval = 0.0
)",
                                     "heated.toml", {"output.path=" + (dir.path() / "dsmc.h5").string()})
                     .config;
  ASSERT_TRUE(c.dsmc.chi.has_value());
  const EnsembleRun run = run_ensemble(c);
  const auto path = write_output(c, run, io::Provenance::now("test"), false, 1.0);
  const auto stored = io::read_run(path);
  EXPECT_EQ(stored.config, c);
  EXPECT_EQ(stored.config.system.solver, config::Solver::dsmc);
  ASSERT_EQ(stored.results.observables.size(), run.results.observables.size());
  for (const auto& w : run.results.observables) {
    const auto& s = series(stored.results, w.name);
    EXPECT_TRUE(s == w) << w.name;
  }
  ASSERT_EQ(stored.results.dynamics.size(), run.results.dynamics.size());
  // The steady temperature at A = 0.001, n = 0.02, r = 0.8 is Ts = 0.028 (first Sonine,
  // md/thermostats/defaults.hpp): from T0 = 0.1 the gas cools towards it, on the ensemble average
  // monotonically (the steps, 5-12% per sample, are many times the 1% noise of 4 x 2000
  // particles), and stays above it.
  const double Ts = thermostat_defaults::steady_temperature(3, 0.02, 1.0, 1.0, 0.8, 0.001, 2000);
  const auto T = series(run.results, "temperature").values.summarise();
  for (std::size_t k = 1; k < T.mean.size(); ++k) EXPECT_LT(T.mean[k], T.mean[k - 1]) << "tau " << k;
  EXPECT_GT(T.mean.back(), Ts);
  EXPECT_LT(T.mean.back(), 0.1);
}

}  // namespace
}  // namespace haff::md::run
