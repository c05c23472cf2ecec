// The white-noise thermostats: exact properties (momentum after every kick, bit-identical
// stop/continue and restore), the energy input, and the steady state against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "md/observers/temperature.hpp"
#include "md/thermostats/defaults.hpp"
#include "tests/support/engine_test_support.hpp"
#include "tests/support/statistics.hpp"

namespace haff::md {
namespace {

using testing::expect_identical;
using testing::mean_and_se;
using testing::Stats;
namespace defaults = thermostat_defaults;

// Checks the total momentum at every kick time (observers run right after the kick).
class MomentumAtKicks final : public Observer<3> {
 public:
  explicit MomentumAtKicks(double dt) : dt_(dt) {}
  double next_time() const override { return dt_ * static_cast<double>(k_ + 1); }
  void sample(const View<3>& v, Clock) override {
    ++k_;
    const Vec<3> P = v.momentum();
    for (double c : P) worst = std::max(worst, std::abs(c));
  }
  double worst = 0.0;

 private:
  double dt_;
  std::uint64_t k_ = 0;
};

// After every kick the centre-of-mass velocity is removed: the total momentum stays at round-off
// (sum of N = 1000 velocities of order 1, each subtraction exact to ~1e-16: bound 1e-12).
TEST(WhiteNoise, MomentumStaysZeroAfterEveryKick) {
  WhiteNoiseParameters p;
  p.A = 0.01;
  p.dt = 0.2;
  Engine<3, ConstantRestitution, WhiteNoise<3>> e(make_initial_state<3>(1000, 0.05), ConstantRestitution(0.8),
                                                  WhiteNoise<3>(p));
  e.start_thermostat();
  MomentumAtKicks obs(p.dt);
  e.add_observer(obs);
  e.run(StopCondition::at_time(40.0));
  EXPECT_EQ(e.counters().global_actions, 200u);
  EXPECT_LT(obs.worst, 1e-12);
  EXPECT_FALSE(e.check_overlaps().overlapping);
}

// Elastic collisions conserve energy, so T grows only by the kicks: (A/12)(1 - 1/N) per unit
// time on average for uniform xi (variance A dt / 12 per component per kick; the centre-of-mass
// removal takes 1/N of it), and the same for Gaussian xi of equal variance. Measured over 16
// realisations; tolerance 3 standard errors of their mean. The statistical error (~1%) comes from
// the v.xi cross terms, whose variance grows with T: the runs start cold (T0 = 0.05) and heat up.
void check_energy_input(NoiseDistribution noise) {
  const std::size_t n = 400;
  const double t_end = 20.0;
  WhiteNoiseParameters p;
  p.A = 0.3;
  p.dt = 0.05;
  p.noise = noise;
  std::vector<double> rate;
  for (std::uint32_t real = 0; real < 16; ++real) {
    p.realisation = real;
    Engine<3, ConstantRestitution, WhiteNoise<3>> e(make_initial_state<3>(n, 0.05, Placement::random, 0.05, 13, real),
                                                    ConstantRestitution(1.0), WhiteNoise<3>(p));
    const double T0 = e.view().temperature();
    e.start_thermostat();
    e.run(StopCondition::at_time(t_end));
    rate.push_back((e.view().temperature() - T0) / t_end);
  }
  const Stats s = mean_and_se(rate);
  const double expected = p.A / 12.0 * (1.0 - 1.0 / static_cast<double>(n));
  std::printf("heating rate %.6f +- %.6f, expected %.6f\n", s.mean, s.se, expected);
  EXPECT_NEAR(s.mean, expected, 3.0 * s.se);
  EXPECT_LT(s.se, 0.02 * expected);
}
TEST(WhiteNoise, EnergyInputRateUniform) {
  check_energy_input(NoiseDistribution::uniform);
}
TEST(WhiteNoise, EnergyInputRateGaussian) {
  check_energy_input(NoiseDistribution::gaussian);
}

// Stop/continue and save/restore are bit-identical with the thermostats (kick counters, Poisson
// times and per-particle counts are part of the state).
template <class Thermo>
void check_heated_split_and_restore() {
  WhiteNoiseParameters p;
  p.A = 0.002;
  p.dt = 0.7;
  auto init = make_initial_state<3>(300, 0.05, Placement::random, 0.2, 4);
  EngineOptions opt;
  opt.reorder_events_per_particle = 3.0;
  Engine<3, ConstantRestitution, Thermo> whole(init, ConstantRestitution(0.85), Thermo(p), opt);
  whole.start_thermostat();
  whole.run(StopCondition::at_tau(8));
  Engine<3, ConstantRestitution, Thermo> split(init, ConstantRestitution(0.85), Thermo(p), opt);
  split.start_thermostat();
  split.run(StopCondition::at_tau(3));
  split.run(StopCondition::at_time(split.time() + 1.3));
  const StateArrays middle = split.save_state();
  split.run(StopCondition::at_tau(8));
  expect_identical(whole.save_state(), split.save_state());
  Engine<3, ConstantRestitution, Thermo> restored(middle, ConstantRestitution(0.85), Thermo(p), opt);
  restored.run(StopCondition::at_tau(8));
  expect_identical(whole.save_state(), restored.save_state());
}
TEST(WhiteNoise, StopContinueAndRestoreAreBitIdentical) {
  check_heated_split_and_restore<WhiteNoise<3>>();
}
TEST(WhiteNoisePoisson, StopContinueAndRestoreAreBitIdentical) {
  check_heated_split_and_restore<WhiteNoisePoisson<3>>();
}

TEST(WhiteNoise, RejectsBadParameters) {
  WhiteNoiseParameters p;
  p.dt = 0.0;
  EXPECT_THROW(WhiteNoise<3>{p}, std::invalid_argument);
  p.dt = 1.0;
  p.A = -1.0;
  EXPECT_THROW(WhiteNoise<3>{p}, std::invalid_argument);
}

}  // namespace
}  // namespace haff::md
