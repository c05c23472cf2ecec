// DSMC of a binary mixture (md/dsmc/simulation_mixture.hpp): the collision with the masses, the
// per-pair rates, the elastic control, and the temperature ratio T1/T2 of the homogeneous cooling
// state and of the white-noise steady state under both noise scalings, against theory::mixture
// (docs/theory.md section 14; species 2 is the reference).
//
// The test mixture: d = 3, n = 0.02, equal sizes, mass ratio m1/m2 = 4, x1 = 0.5, r = 0.8 for every
// pair (chi_ij from theory/closed_form/mixture_statics.hpp), N = 4000, 10 realisations.
// Tolerances of the ratios: |DSMC - Maxwellian| <= |Maxwellian - first Sonine| + 3 SE, the gap
// being how far the theory's own two levels disagree (the Maxwellian level neglects the a2_i, the
// first Sonine level keeps them linearly; docs/theory.md section 14 estimates the Maxwellian
// level's error at about 1% for these parameters) and SE the standard error of the mean ratio over
// the independent realisations (each a time average over many collision times).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "md/dsmc/simulation.hpp"
#include "md/init/velocities.hpp"
#include "md/stats/running.hpp"
#include "md/thermostats/white_noise.hpp"
#include "theory/closed_form/mixture_statics.hpp"
#include "theory/mixture.hpp"

namespace haff::md::dsmc {
namespace {

namespace th = haff::theory;

constexpr int D = 3;
constexpr double density = 0.02;
constexpr double mass_ratio = 4.0;

struct Species {
  double m1 = mass_ratio, m2 = 1.0, s1 = 1.0, s2 = 1.0;
  std::uint32_t n1 = 2000, n2 = 2000;
  double r = 0.8;
};

Parameters mixture_parameters(const Species& sp, std::uint64_t realisation, NoiseScaling scaling) {
  Parameters p;
  p.number_density = density;
  p.seed = 29;
  p.realisation = realisation;
  auto& m = p.mixture;
  m.mass = {sp.m1, sp.m2};
  m.sigma = {sp.s1, sp.s2};
  m.count = {sp.n1, sp.n2};
  const double N = sp.n1 + sp.n2;
  const std::vector<double> x{sp.n1 / N, sp.n2 / N}, sigma{sp.s1, sp.s2};
  m.chi = th::closed_form::mixture_contact_values(D, density, x, sigma);
  m.restitution.assign(4, 1.0);
  m.scaling = scaling;
  p.mass = x[0] * sp.m1 + x[1] * sp.m2;
  return p;
}

std::vector<Vec<D>> initial_velocities(const Species& sp, std::uint64_t realisation) {
  std::vector<double> masses(sp.n1, sp.m1);
  masses.insert(masses.end(), sp.n2, sp.m2);
  return draw_mixture_velocities<D>(masses, VelocityDistribution::gaussian, 1.0, 29, realisation);
}

// T_s = m_s <|v - u|^2>_s / d, u the mass-averaged velocity.
template <class Sim>
std::array<double, 2> species_temperatures(const Sim& sim, const Species& sp) {
  const auto v = sim.velocities();
  Vec<D> P{};
  double M = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double m = sim.species(i) == 0 ? sp.m1 : sp.m2;
    for (int k = 0; k < D; ++k) P[k] += m * v[i][k];
    M += m;
  }
  std::array<double, 2> s{}, n{};
  for (std::size_t i = 0; i < v.size(); ++i) {
    double c2 = 0.0;
    for (int k = 0; k < D; ++k) c2 += (v[i][k] - P[k] / M) * (v[i][k] - P[k] / M);
    s[sim.species(i)] += c2;
    n[sim.species(i)] += 1.0;
  }
  return {sp.m1 * s[0] / (D * n[0]), sp.m2 * s[1] / (D * n[1])};
}

th::Mixture theory_mixture(const Species& sp) {
  th::BinaryMixtureInputs in;
  in.d = D;
  in.n = density;
  in.mass_ratio = sp.m1 / sp.m2;
  in.size_ratio = sp.s1 / sp.s2;
  in.x1 = static_cast<double>(sp.n1) / (sp.n1 + sp.n2);
  in.r11 = in.r22 = in.r12 = sp.r;
  return th::binary_mixture(in);
}

// The mean of T1/T2 over sample points tau_start, tau_start + step, ..., tau_end of each
// realisation; the result's mean and standard error are over the realisations.
template <class Thermostat>
stats::RunningStats measured_ratio(const Species& sp, int realisations, double tau_start, double tau_end, double step,
                                   const ThermostatParameters* kicks, NoiseScaling scaling) {
  stats::RunningStats over;
  for (int k = 0; k < realisations; ++k) {
    const auto r = static_cast<std::uint64_t>(k);
    Thermostat thermostat = kicks ? Thermostat(*kicks) : Thermostat();
    Simulation<D, HardSphereKernel<D>, Thermostat> sim(initial_velocities(sp, r), mixture_parameters(sp, r, scaling),
                                                       thermostat);
    sim.run(StopCondition::at_tau(5.0));  // elastic equilibration
    sim.reset_clock();
    sim.set_restitution(sp.r);
    sim.start_thermostat();
    stats::RunningStats ratio;
    for (double tau = tau_start; tau <= tau_end + 1e-9; tau += step) {
      sim.run(StopCondition::at_tau(tau));
      const auto T = species_temperatures(sim, sp);
      ratio.add(T[0] / T[1]);
    }
    over.add(ratio.mean());
  }
  return over;
}

// Momentum is conserved with the masses and the energy loss is the counted one, for unequal masses
// and sizes, with both kernels, at round-off.
template <class Kernel>
void check_conservation(const char* label) {
  SCOPED_TRACE(label);
  Species sp;
  sp.m1 = 3.0;
  sp.m2 = 0.5;
  sp.s1 = 2.0;
  sp.n1 = 300;
  sp.n2 = 700;
  Parameters p = mixture_parameters(sp, 0, NoiseScaling::force);
  if constexpr (Kernel::kind == KernelKind::maxwell) p.maxwell_frequency = 1.0;
  Simulation<D, Kernel> sim(initial_velocities(sp, 0), p);
  sim.set_restitution_matrix({0.7, 0.8, 0.8, 0.9});
  auto energy_and_momentum = [&] {
    const auto v = sim.velocities();
    double e = 0.0, scale = 0.0;
    Vec<D> P{};
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double m = sim.species(i) == 0 ? sp.m1 : sp.m2;
      e += 0.5 * m * norm2<D>(v[i]);
      scale += m * std::sqrt(norm2<D>(v[i]));
      for (int k = 0; k < D; ++k) P[k] += m * v[i][k];
    }
    return std::tuple{e, std::sqrt(norm2<D>(P)), scale};
  };
  const auto [e0, p0, s0] = energy_and_momentum();
  sim.run(StopCondition::at_collisions(50'000));
  const auto [e1, p1, s1] = energy_and_momentum();
  EXPECT_LT(p0, 1e-12 * s0);
  // Round-off of 10^5 impulses: well below 1e-10 of the sum of |m v|.
  EXPECT_LT(p1, 1e-10 * s0) << "momentum after 5e4 collisions";
  EXPECT_LT(e1, 0.5 * e0) << "the gas cools";
  EXPECT_NEAR(e0 - e1, sim.counters().energy_loss, 1e-9 * e0);
}

TEST(DsmcMixture, CollisionsConserveMomentumWithTheMasses) {
  check_conservation<HardSphereKernel<D>>("hard spheres");
  check_conservation<MaxwellKernel<D>>("Maxwell");
}

// In elastic equilibrium (Maxwellian at one temperature T) the pairs of species I, J collide at the
// Boltzmann-Enskog rate N_I n_J chi_IJ pi sigma_IJ^2 <|g|> (halved for I = J), <|g|> =
// sqrt(8 T / (pi mu_IJ)): the per-pair normalisation and majorants. Unequal sizes and masses; the
// tolerance is 4 Poisson standard deviations of each count (about 1e5 collisions each).
class PairCounter final : public Observer<D> {
 public:
  explicit PairCounter(const std::vector<std::size_t>& species) : species_(species) {}
  [[nodiscard]] double next_tau() const override { return std::numeric_limits<double>::infinity(); }
  [[nodiscard]] double next_time() const override { return std::numeric_limits<double>::infinity(); }
  void sample(const View<D>&, Clock) override {}
  [[nodiscard]] bool wants_collisions() const override { return true; }
  void on_collision(const CollisionEvent<D>& c) override {
    const std::size_t a = species_[c.i], b = species_[c.j];
    ++counts[std::min(a, b) * 2 + std::max(a, b)];
  }
  std::array<double, 4> counts{};

 private:
  const std::vector<std::size_t>& species_;
};

TEST(DsmcMixture, PairsCollideAtTheirBoltzmannEnskogRates) {
  Species sp;
  sp.m1 = 4.0;
  sp.s1 = 2.0;
  sp.n1 = 1000;
  sp.n2 = 3000;
  Simulation<D, HardSphereKernel<D>> sim(initial_velocities(sp, 1), mixture_parameters(sp, 1, NoiseScaling::force));
  sim.run(StopCondition::at_tau(5.0));
  std::vector<std::size_t> species(sp.n1 + sp.n2);
  for (std::size_t i = 0; i < species.size(); ++i) species[i] = sim.species(i);
  PairCounter counter(species);
  sim.add_observer(counter);
  const double t0 = sim.time();
  sim.run(StopCondition::at_tau(105.0));
  const double elapsed = sim.time() - t0;
  const double N = sp.n1 + sp.n2;
  const std::vector<double> x{sp.n1 / N, sp.n2 / N}, sig{sp.s1, sp.s2};
  const auto chi = th::closed_form::mixture_contact_values(D, density, x, sig);
  const double m[2] = {sp.m1, sp.m2}, count[2] = {static_cast<double>(sp.n1), static_cast<double>(sp.n2)};
  for (int a = 0; a < 2; ++a)
    for (int b = a; b < 2; ++b) {
      const double s = 0.5 * (sig[a] + sig[b]), mu = m[a] * m[b] / (m[a] + m[b]);
      const double g = std::sqrt(8.0 * 1.0 / (std::numbers::pi * mu));  // T = 1 (elastic, T0 = 1)
      const double rate =
          count[a] * density * x[b] * chi[a * 2 + b] * std::numbers::pi * s * s * g * (a == b ? 0.5 : 1.0);
      const double expected = rate * elapsed, got = counter.counts[a * 2 + b];
      std::printf("pair %d%d: %.0f collisions, expected %.0f (%.4f)\n", a, b, got, expected, got / expected - 1.0);
      EXPECT_NEAR(got, expected, 4.0 * std::sqrt(expected)) << "pair " << a << b;
    }
}

// Elastic control: species started at T1 = 3 T2 relax to one temperature; the mean of T1/T2 over
// tau = 10..60 of 6 realisations is 1 within 4 standard errors (exact: energy equipartition).
TEST(DsmcMixture, ElasticMixtureReachesOneTemperature) {
  Species sp;
  sp.r = 1.0;
  stats::RunningStats over;
  for (int k = 0; k < 6; ++k) {
    const auto r = static_cast<std::uint64_t>(k);
    auto v = initial_velocities(sp, r);
    // Heat species 1 threefold (its momentum is rescaled too, then the mass-averaged velocity removed).
    Vec<D> P{};
    double M = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double m = i < sp.n1 ? sp.m1 : sp.m2;
      if (i < sp.n1)
        for (auto& c : v[i]) c *= std::sqrt(3.0);
      for (int d = 0; d < D; ++d) P[d] += m * v[i][d];
      M += m;
    }
    for (auto& vi : v)
      for (int d = 0; d < D; ++d) vi[d] -= P[d] / M;
    Simulation<D, HardSphereKernel<D>> sim(v, mixture_parameters(sp, r, NoiseScaling::force));
    const auto T = species_temperatures(sim, sp);
    EXPECT_NEAR(T[0] / T[1], 3.0, 0.3);
    stats::RunningStats ratio;
    for (double tau = 10.0; tau <= 60.0; tau += 1.0) {
      sim.run(StopCondition::at_tau(tau));
      const auto Ts = species_temperatures(sim, sp);
      ratio.add(Ts[0] / Ts[1]);
    }
    over.add(ratio.mean());
  }
  std::printf("elastic T1/T2 = %.5f +- %.5f\n", over.mean(), over.error());
  EXPECT_NEAR(over.mean(), 1.0, 4.0 * over.error());
  EXPECT_LT(over.error(), 0.01) << "the check resolves 1%";
}

void check_ratio(const char* label, const stats::RunningStats& dsmc, double maxwellian, double sonine) {
  const double tolerance = std::abs(maxwellian - sonine) + 3.0 * dsmc.error();
  std::printf(
      "%s: T1/T2 DSMC %.4f +- %.4f, theory Maxwellian %.4f, first Sonine %.4f; |DSMC - Maxwellian| = %.4f, "
      "tolerance %.4f\n",
      label, dsmc.mean(), dsmc.error(), maxwellian, sonine, std::abs(dsmc.mean() - maxwellian), tolerance);
  EXPECT_NEAR(dsmc.mean(), maxwellian, tolerance) << label;
  EXPECT_LT(dsmc.error(), 0.01) << label << ": the statistics resolve 1%";
}

// The homogeneous cooling state: T1/T2 constant as the gas cools, against Garzo-Dufty.
TEST(DsmcMixture, CoolingStateTemperatureRatioAgreesWithTheory) {
  const Species sp;
  const auto m = theory_mixture(sp);
  const auto maxwellian = th::mixture_cooling_state(m, th::SonineApproximation::maxwellian).temperature_fractions;
  const auto sonine = th::mixture_cooling_state(m, th::SonineApproximation::linear).temperature_fractions;
  const auto dsmc = measured_ratio<NoThermostat<D>>(sp, 10, 10.0, 60.0, 1.0, nullptr, NoiseScaling::force);
  check_ratio("cooling state", dsmc, maxwellian[0] / maxwellian[1], sonine[0] / sonine[1]);
}

// The white-noise steady state under both scalings: kicks every 1/20 of a mean free time at the
// steady temperature (the discrete kicks shift a2, hence the cooling rates, at O(dt): Delta a2 of
// the one-species gas is below 1% of a2 there, docs/dsmc.md), started near the steady state.
void check_heated(NoiseScaling scaling, const char* label) {
  const Species sp;
  const auto m = theory_mixture(sp);
  th::MixtureHeating h;
  h.amplitude = 0.05;
  h.particles = sp.n1 + sp.n2;
  h.scaling = scaling == NoiseScaling::force ? th::NoiseScaling::force : th::NoiseScaling::velocity;
  const auto steady = th::mixture_steady_state(m, h, th::SonineApproximation::maxwellian);
  const auto maxwellian = th::mixture_heated_ratios(m, h, th::SonineApproximation::maxwellian);
  const auto sonine = th::mixture_heated_ratios(m, h, th::SonineApproximation::linear);
  ThermostatParameters kicks;
  kicks.A = h.amplitude;
  kicks.dt = 0.05 / steady.collision_rate;  // 1/20 of the mean free time 1/(d tau/dt)
  kicks.scaling = scaling;
  kicks.seed = 29;
  const auto dsmc = measured_ratio<WhiteNoise<D>>(sp, 10, 20.0, 80.0, 1.0, &kicks, scaling);
  check_ratio(label, dsmc, maxwellian[0], sonine[0]);
}

TEST(DsmcMixture, HeatedTemperatureRatioAgreesWithTheoryForForceScaling) {
  check_heated(NoiseScaling::force, "heated, force scaling");
}

TEST(DsmcMixture, HeatedTemperatureRatioAgreesWithTheoryForVelocityScaling) {
  check_heated(NoiseScaling::velocity, "heated, velocity scaling");
}

// A checkpoint of a heated mixture continues bit for bit.
TEST(DsmcMixture, CheckpointContinuesBitForBit) {
  Species sp;
  sp.n1 = 100;
  sp.n2 = 300;
  ThermostatParameters kicks;
  kicks.A = 0.05;
  kicks.dt = 0.5;
  kicks.scaling = NoiseScaling::velocity;
  using Sim = Simulation<D, HardSphereKernel<D>, WhiteNoise<D>>;
  Sim a(initial_velocities(sp, 3), mixture_parameters(sp, 3, NoiseScaling::velocity), WhiteNoise<D>(kicks));
  a.set_restitution_matrix({0.8, 0.7, 0.7, 0.9});
  a.start_thermostat();
  a.run(StopCondition::at_tau(3.0));
  Sim b(a.save_state(), WhiteNoise<D>(kicks));
  a.run(StopCondition::at_tau(10.0));
  b.run(StopCondition::at_tau(10.0));
  EXPECT_EQ(a.velocities(), b.velocities());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_GT(a.counters().global_actions, 0u);
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(b.species(i), i < sp.n1 ? 0u : 1u);
}

}  // namespace
}  // namespace haff::md::dsmc
