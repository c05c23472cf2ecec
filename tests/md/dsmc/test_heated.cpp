// The white-noise-heated gas in DSMC, driven by the engine's thermostats
// (md/thermostats/white_noise.hpp, white_noise_poisson.hpp): the energy input, the steady temperature Ts and a2
// of the steady state against kinetic theory.
//
// Finite kick interval. The kicks are discrete: each adds an increment delta (per component
// variance sigma^2 = A s^2 dt) at rate 1/dt per particle, globally or at Poisson times. Per unit
// time they add 2(d+2) A s^2 <v^2> + E|delta|^4 / dt to <v^4>, with E|delta|^4 = kappa d(d+2) sigma^4,
// kappa = 1 for Gaussian and (d + 4/5)/(d + 2) for uniform components. The fourth-moment balance of
// the steady state then reads mu_4 = (d+2)(1 + delta_dt) mu_2 with delta_dt = kappa A s^2 dt/(2T),
// and to first Sonine order a2 shifts by
//     Delta a2 = (d+2) mu_2[0] delta_dt / (mu_4[1] - (d+2) mu_2[1])
// (coefficients of theory::collision_moment_coefficients): O(dt), 4% of a2 at r = 0.8 when the kick
// interval is 1/50 of the mean free time. The Fokker-Planck limit dt -> 0 is the theory's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "md/dsmc/simulation.hpp"
#include "md/init/velocities.hpp"
#include "md/observers/schedule.hpp"
#include "md/observers/velocity_moments.hpp"
#include "md/stats/blocking.hpp"
#include "md/stats/running.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"
#include "theory/collision_frequency.hpp"
#include "theory/heating.hpp"
#include "theory/second_sonine.hpp"
#include "theory/sonine.hpp"
#include "theory/statics.hpp"
#include "theory/steady_state.hpp"

namespace haff::md::dsmc {
namespace {

namespace th = haff::theory;
using stats::RunningStats;

// kappa of the fourth moment of the kick (see the file comment).
double kick_kurtosis_factor(int d, NoiseDistribution noise) {
  return noise == NoiseDistribution::gaussian ? 1.0 : (d + 0.8) / (d + 2.0);
}
// First-Sonine shift of a2 from a kick interval dt at temperature T (see the file comment).
double a2_shift_from_dt(int d, double r, double A, double dt, double T, NoiseDistribution noise) {
  const auto m = th::collision_moment_coefficients(d, r);
  const double delta = kick_kurtosis_factor(d, noise) * A * (1.0 / 12.0) * dt / (2.0 * T);
  return (d + 2.0) * m.mu2[0] * delta / (m.mu4[1] - (d + 2.0) * m.mu2[1]);
}

// --- energy input -------------------------------------------------------------------------------

// Elastic collisions conserve energy, so T(t) = T0 + H t on average with H = A s^2 (1 - 1/N)
// [theory::heating_rate]: the kick adds variance A s^2 per unit time per component, of which the
// fraction 1/N is carried by the centre of mass (removed by the global kicks, subtracted from T by
// the centre-of-mass frame of the Poisson kicks). Per realisation (T(t) - T0)/(H t) has mean 1;
// the tolerance is 4 standard errors over 100 realisations (T rises by 0.4 over the run).
template <template <int> class Thermostat>
void check_energy_input(WhiteNoiseParameters kicks, const char* label) {
  constexpr int D = 3;
  const std::size_t N = 500;
  const double t_end = 500.0;
  const double H = th::heating_rate(th::WhiteNoiseHeating{kicks.A, 1.0 / 12.0, static_cast<long long>(N)});
  RunningStats ratio;
  for (int k = 0; k < 100; ++k) {
    Parameters p;
    p.restitution = 1.0;
    p.seed = 9;
    p.realisation = static_cast<std::uint64_t>(k);
    kicks.realisation = static_cast<std::uint32_t>(k);
    Simulation<D, HardSphereKernel<D>, Thermostat<D>> sim(
        draw_velocities<D>(N, VelocityDistribution::gaussian, 1.0, 1.0, 5, static_cast<std::uint64_t>(k)), p,
        Thermostat<D>(kicks));
    sim.start_thermostat();
    sim.run(StopCondition::at_time(t_end));
    ratio.add((sim.view().temperature() - 1.0) / (H * t_end));
  }
  std::printf("%s: (T - T0)/(H t) = %.4f +- %.4f\n", label, ratio.mean(), ratio.error());
  EXPECT_NEAR(ratio.mean(), 1.0, 4.0 * ratio.error()) << label;
}

TEST(Heated, EnergyInputIsTheHeatingRate) {
  // The energy input does not depend on dt: a few kicks per particle and unit time suffice.
  WhiteNoiseParameters kicks;
  kicks.A = 0.01;
  kicks.dt = 2.5;
  check_energy_input<WhiteNoise>(kicks, "global kicks");
  check_energy_input<WhiteNoisePoisson>(kicks, "Poisson kicks");
}

// --- the steady state ---------------------------------------------------------------------------

// d = 3, r = 0.8, n = 0.02, N = 5000, A chosen so that the theory's Ts is 1; kick interval
// 1/50 (global) or 1/10 (Poisson) of the mean free time, uniform components (the paper's kick). After tau = 20 from T0
// = 1 (the relaxation rate is 3 eps_tau/(2d) = 0.18 per collision), T and a2 are sampled once per
// collision per particle for 400 collisions per particle; errors by blocking.
// Ts: theory::steady_state (first Sonine factor 1 + 3 a2/16 with van Noije & Ernst's a2). Its model
// error is the a2 dependence, dTs/Ts = -(1/8) d a2, taken with the first-to-second Sonine change
// of a2 twice over (below 2e-4), plus the finite-dt effects on the mean temperature, of order
// (zeta dt)^2 < 1e-5; tolerance 4 standard errors plus those.
// a2: van Noije & Ernst plus the dt shift above; model error twice the change from the first to
// the second Sonine approximation (theory::second_sonine: the truncation error is assumed to fall at
// least by half per order, as the cooling-state measurements of HardSpheres.CoolingStateA2 confirm)
// plus the whole dt shift: measured over dt = 0.01-0.2 mean free times (docs/dsmc.md) the shift
// of the Poisson kicks is about 0.6 times the estimate, and that of the global kicks, whose
// temperature saw-tooths, is smaller still and of the other sign.
template <template <int> class Thermostat>
void check_steady_state(NoiseDistribution noise, double dt_over_mean_free_time, const char* label) {
  constexpr int D = 3;
  const double r = 0.8, n = 0.02;
  const std::size_t N = 5000;
  const th::Gas gas{D, n, 1.0, 1.0};
  const double a2_vne = th::a2_linear(D, r, th::SonineState::white_noise);
  const double a2_second = th::second_sonine(D, r, th::SonineState::white_noise).a2;
  // Heating for Ts = 1: H = (eps/d)(1 + 3a2/16) omega_M(1).
  const double H = (1.0 - r * r) / D * (1.0 + 3.0 * a2_vne / 16.0) * th::collision_frequency_unit_temperature(gas);
  WhiteNoiseParameters kicks;
  kicks.noise = noise;
  kicks.seed = 1;
  kicks.A = 12.0 * H / (1.0 - 1.0 / static_cast<double>(N));
  const th::SteadyState ss =
      th::steady_state(gas, r, th::WhiteNoiseHeating{kicks.A, 1.0 / 12.0, static_cast<long long>(N)});
  kicks.dt = dt_over_mean_free_time * ss.mean_free_time;
  Parameters p;
  p.number_density = n;
  p.chi = th::contact_value(gas);
  p.restitution = r;
  p.seed = 77;
  Simulation<D, HardSphereKernel<D>, Thermostat<D>> sim(
      draw_velocities<D>(N, VelocityDistribution::gaussian, 1.0, 1.0, 3, 0), p, Thermostat<D>(kicks));
  sim.start_thermostat();
  sim.run(StopCondition::at_tau(20));
  sim.reset_clock();
  VelocityMomentsRecorder<D> obs(Clock::tau, SampleSchedule::linear(Clock::tau, 0.0, 1.0, 400).points());
  sim.add_observer(obs);
  sim.run(StopCondition::at_tau(400));
  ASSERT_EQ(obs.samples_taken(), obs.points().size());
  std::vector<double> T, a2;
  for (std::size_t k = 0; k < obs.samples_taken(); ++k) {
    T.push_back(obs.at(k)[0] / D);  // T = m <c^2> / d, m = 1
    a2.push_back(obs.at(k)[2]);
  }
  const auto bT = stats::blocking_analysis(T);
  const auto ba = stats::blocking_analysis(a2);
  const double shift = a2_shift_from_dt(D, r, kicks.A, kicks.dt, ss.Ts, kicks.noise);
  const double a2_model_error = 2.0 * std::abs(a2_second - a2_vne) + std::abs(shift);
  const double Ts_model_error = ss.Ts * (2.0 * std::abs(a2_second - a2_vne) / 8.0 + 1e-5);
  std::printf(
      "%s (dt = %.3g mean free times): Ts = %.5f +- %.5f (theory %.5f); a2 = %.5f +- %.5f (VNE %.5f, "
      "second Sonine %.5f, dt shift %+.5f)\n",
      label, dt_over_mean_free_time, bT.mean, bT.error(), ss.Ts, ba.mean, ba.error(), a2_vne, a2_second, shift);
  EXPECT_NEAR(bT.mean, ss.Ts, 4.0 * bT.error() + Ts_model_error) << label;
  EXPECT_NEAR(ba.mean, a2_vne + shift, 4.0 * ba.error() + a2_model_error) << label;
}

TEST(Heated, SteadyTemperatureAndA2GlobalKicks) {
  check_steady_state<WhiteNoise>(NoiseDistribution::uniform, 0.02, "global uniform kicks");
}
TEST(Heated, SteadyTemperatureAndA2PoissonKicks) {
  check_steady_state<WhiteNoisePoisson>(NoiseDistribution::uniform, 0.1, "Poisson uniform kicks");
}

}  // namespace
}  // namespace haff::md::dsmc
