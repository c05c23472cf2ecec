// Invariants of the windowed engine: conservation and energy bookkeeping, no overlaps, the
// Enskog collision rate, stop/continue and checkpoint restore bit-identical, thermostat kicks at
// the cell engine's instants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/md/edmd/windows/windows_test_support.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md::windows {
namespace {

// Elastic gas over 10^6 collisions: energy to 1e-10 relative and momentum to 1e-11 (the cell
// engine's test and bounds, tests/md/edmd/test_engine.cpp).
TEST(WindowsInvariants, ElasticGasConservesEnergyAndMomentum) {
  auto init = make_initial_state<3>(500, number_density_for_packing_fraction<3>(0.1, 1.0), Placement::random, 1.0, 31);
  Engine<3, ConstantRestitution> e(init, ConstantRestitution(1.0));
  const double E0 = e.view().kinetic_energy();
  e.run(StopCondition::at_collisions(1000000));
  EXPECT_EQ(e.counters().collisions, 1000000u);
  EXPECT_NEAR(e.view().kinetic_energy() / E0 - 1.0, 0.0, 1e-10);
  const auto P = e.view().momentum();
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(P[k]), 1e-11);
  EXPECT_FALSE(e.check_overlaps().overlapping);
}

// Inelastic: the energy lost equals the sum of the collisions' losses (round-off, 1e-10).
TEST(WindowsInvariants, EnergyBookkeepingInelastic) {
  auto init = make_initial_state<2>(2000, 0.02, Placement::random, 1.0, 32);
  Engine<2, TCModel> e(init, TCModel(0.8, 1e-4));
  const double E0 = e.view().kinetic_energy();
  e.run(StopCondition::at_tau(20));
  EXPECT_NEAR((E0 - e.view().kinetic_energy()) / e.counters().energy_loss, 1.0, 1e-10);
  const auto P = e.view().momentum();
  for (int k = 0; k < 2; ++k) EXPECT_LT(std::abs(P[k]), 1e-11);
}

template <int D>
void run_and_check_overlaps(double phi, double r, Placement placement, std::size_t n) {
  auto init = make_initial_state<D>(n, number_density_for_packing_fraction<D>(phi, 1.0), placement, 1.0, 5);
  EngineOptions opt;
  opt.overlap_check_every = 5000;  // throws on the first overlap
  Engine<D, ConstantRestitution> e(init, ConstantRestitution(r), {}, opt);
  e.run(StopCondition::at_tau(30));
  const OverlapReport o = e.check_overlaps();
  EXPECT_FALSE(o.overlapping) << "min distance " << o.min_distance;
  EXPECT_GT(o.min_distance, 1.0 - 1e-12);
}
TEST(WindowsInvariants, NoOverlaps) {
  run_and_check_overlaps<3>(0.0105, 0.9, Placement::random, 2000);
  run_and_check_overlaps<3>(0.5, 0.95, Placement::lattice, 1000);
  run_and_check_overlaps<2>(0.02, 0.8, Placement::random, 2000);
  run_and_check_overlaps<2>(0.6, 1.0, Placement::lattice, 1000);
}

// Enskog collision frequency in elastic equilibrium, 4 sqrt(pi) chi n sigma^2 sqrt(T/m) in 3D
// (chi Carnahan-Starling), measured over 10 blocks of tau = 10 after tau = 10 of equilibration.
// Blocks of 10 collisions per particle are practically independent; the tolerance is 3 standard
// errors plus 1% (accuracy of the contact value and O(1/N) finite-size effects), as in
// tests/md/edmd/test_physics.cpp.
TEST(WindowsInvariants, EnskogCollisionRate) {
  const double phi = 0.0105, n = number_density_for_packing_fraction<3>(phi, 1.0);
  const std::size_t N = 4000;
  Engine<3, ConstantRestitution> e(make_initial_state<3>(N, n, Placement::random, 1.0, 33), ConstantRestitution(1.0));
  e.run(StopCondition::at_tau(10));
  e.reset_clock();
  const double T = e.view().temperature();
  const double chi = (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3);
  const double enskog = 4.0 * std::sqrt(std::numbers::pi) * chi * n * std::sqrt(T);
  std::vector<double> f;
  double t0 = 0.0, c0 = 0.0;
  for (int b = 1; b <= 10; ++b) {
    e.run(StopCondition::at_tau(10.0 * b));
    const double c = static_cast<double>(e.counters().collisions);
    f.push_back(2.0 * (c - c0) / (static_cast<double>(N) * (e.time() - t0)) / enskog);
    t0 = e.time();
    c0 = c;
  }
  double m = 0.0, s2 = 0.0;
  for (double x : f) m += x / static_cast<double>(f.size());
  for (double x : f) s2 += (x - m) * (x - m) / static_cast<double>(f.size() - 1);
  const double se = std::sqrt(s2 / static_cast<double>(f.size()));
  EXPECT_NEAR(m, 1.0, 3.0 * se + 0.01);
}

// Stopping and continuing, and saving and restoring, leave the trajectory bit for bit unchanged.
template <int D, class Rule, class Thermostat>
void expect_split_and_restore_identical(const InitialState<D>& init, const Rule& rule, const Thermostat& thermo) {
  Engine<D, Rule, Thermostat> whole(init, rule, thermo);
  whole.start_thermostat();
  whole.run(StopCondition::at_tau(6));
  Engine<D, Rule, Thermostat> split(init, rule, thermo);
  split.start_thermostat();
  split.run(StopCondition::at_tau(2));
  split.run(StopCondition::at_time(split.time() + 1.0));
  const StateArrays saved = split.save_state();
  Engine<D, Rule, Thermostat> restored(saved, rule, thermo);
  restored.run(StopCondition::at_tau(6));
  md::testing::expect_identical(whole.save_state(), restored.save_state());
  split.run(StopCondition::at_tau(6));
  md::testing::expect_identical(whole.save_state(), split.save_state());
}
TEST(WindowsInvariants, StopContinueAndRestoreAreBitIdentical) {
  expect_split_and_restore_identical<3>(make_initial_state<3>(1000, 0.02, Placement::random, 1.0, 34),
                                        ConstantRestitution(0.9), NoThermostat<3>{});
  expect_split_and_restore_identical<2>(make_initial_state<2>(1000, 0.05, Placement::random, 1.0, 35),
                                        TCModel(0.8, 1e-3), NoThermostat<2>{});
  WhiteNoiseParameters p;
  p.A = 0.01;
  p.dt = 0.5;
  expect_split_and_restore_identical<3>(make_initial_state<3>(1000, 0.02, Placement::random, 1.0, 36),
                                        ConstantRestitution(0.8), WhiteNoise<3>(p));
  expect_split_and_restore_identical<3>(make_initial_state<3>(1000, 0.02, Placement::random, 1.0, 37),
                                        ConstantRestitution(0.8), WhiteNoisePoisson<3>(p));
}

// Heated gas: the global kicks come at the same instants as in the cell engine (the window ends
// at each kick, whose pass is the rebuild), and no pair overlaps.
TEST(WindowsInvariants, WhiteNoiseKicksAtTheCellEngineInstants) {
  WhiteNoiseParameters p;
  p.A = 0.01;
  p.dt = 0.7;
  const auto init = make_initial_state<3>(2000, 0.02, Placement::random, 1.0, 38);
  md::Engine<3, ConstantRestitution, WhiteNoise<3>> cells(init, ConstantRestitution(0.8), WhiteNoise<3>(p));
  EngineOptions opt;
  opt.overlap_check_every = 20000;
  Engine<3, ConstantRestitution, WhiteNoise<3>> windows(init, ConstantRestitution(0.8), WhiteNoise<3>(p), opt);
  cells.start_thermostat();
  windows.start_thermostat();
  for (const double t : {0.69, 0.71, 7.0 - 1e-9, 7.0, 50.0}) {
    cells.run(StopCondition::at_time(t));
    windows.run(StopCondition::at_time(t));
    EXPECT_EQ(windows.counters().global_actions, cells.counters().global_actions) << "t = " << t;
  }
  EXPECT_GT(windows.counters().collisions, 5000u);
  EXPECT_FALSE(windows.check_overlaps().overlapping);
  EXPECT_LE(windows.scheme_stats().window_length, p.dt * (1.0 + 1e-12));
}

}  // namespace
}  // namespace haff::md::windows
