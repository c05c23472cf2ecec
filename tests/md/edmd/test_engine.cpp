// Exact behaviour of the engine: collision rule, periodic images, conservation, overlaps,
// observers' sample points, stop/continue and checkpoint identity, collapse detection.
#include <gtest/gtest.h>

#include <cmath>

#include "md/observers/temperature.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md {
namespace {

using testing::expect_identical;
using testing::two_particles;

TEST(Engine, HeadOnElasticCollisionAtTheExactTime) {
  Engine<3, ConstantRestitution> e(two_particles<3>({3, 5, 5}, {1, 0, 0}, {6, 5, 5}, {-1, 0, 0}),
                                   ConstantRestitution(1.0));
  const auto res = e.run(StopCondition::at_collisions(1));
  EXPECT_EQ(res.reason, StopReason::collisions);
  // Gap 3 - 1 closes at relative speed 2: t = 1, computed exactly as 8 / (2 + 6).
  EXPECT_EQ(e.time(), 1.0);
  const auto v = e.view();
  const std::size_t a = v.id(0) == 0 ? 0 : 1;
  EXPECT_EQ(v.velocity(a)[0], -1.0);
  EXPECT_EQ(v.velocity(1 - a)[0], 1.0);
  EXPECT_EQ(v.position(a)[0], 4.0);
}

TEST(Engine, InelasticRuleIsPaperEquationOne) {
  // n = (x_i - x_j)/sigma = -e_x for i = particle 0; (v_i - v_j).n = -2;
  // v_i' = v_i - (1 + r)/2 (-2) n = 1 - (1 + r) = -r for r = 0.5: -0.5, and v_j' = +0.5.
  Engine<2, ConstantRestitution> e(two_particles<2>({3, 5}, {1, 0}, {6, 5}, {-1, 0}), ConstantRestitution(0.5));
  e.run(StopCondition::at_collisions(1));
  const auto v = e.view();
  const std::size_t a = v.id(0) == 0 ? 0 : 1;
  EXPECT_DOUBLE_EQ(v.velocity(a)[0], -0.5);
  EXPECT_DOUBLE_EQ(v.velocity(1 - a)[0], 0.5);
  // Energy lost: (1 - r^2)/4 m v_n^2 = 0.75/4 * 4 = 0.75.
  EXPECT_DOUBLE_EQ(e.counters().energy_loss, 0.75);
  EXPECT_DOUBLE_EQ(e.view().kinetic_energy(), 1.0 - 0.75);
}

TEST(Engine, CollidesThroughThePeriodicBoundary) {
  // Minimum-image distance 1.6 across x = 0: gap 0.6 at relative speed 2 closes at t = 0.3.
  Engine<3, ConstantRestitution> e(two_particles<3>({0.6, 5, 5}, {-1, 0, 0}, {9.0, 5, 5}, {1, 0, 0}),
                                   ConstantRestitution(1.0));
  e.run(StopCondition::at_collisions(1));
  EXPECT_NEAR(e.time(), 0.3, 1e-14);
  const auto v = e.view();
  const std::size_t a = v.id(0) == 0 ? 0 : 1;
  EXPECT_EQ(v.velocity(a)[0], 1.0);
  // Particle 1 moved from 9.0 to 9.3 then wrapped? No: it reached 9.3 < 10. Particle 0 reached 0.3.
  EXPECT_NEAR(v.position(a)[0], 0.3, 1e-14);
  EXPECT_NEAR(v.unwrapped_position(1 - a)[0], 9.3, 1e-14);
  // After 10 time units particle 0 has moved +9.7 from 0.3, still inside one image; particle 1
  // moved -9.7 from 9.3 and wrapped: unwrapped positions keep the displacement.
  e.run(StopCondition::at_time(e.time() + 1.0));
  const auto w = e.view();
  const std::size_t b = w.id(0) == 0 ? 0 : 1;
  EXPECT_NEAR(w.unwrapped_position(b)[0], 1.3, 1e-12);
}

// Elastic gas over 10^6 collisions: energy conserved to 1e-10 relative (round-off of ~1e-16 per
// collision, growing at worst linearly: 1e-10), momentum stays at round-off (random walk of ~2e-16
// per collision: ~3e-13 after 10^6; the bound 1e-11 leaves a factor 30).
TEST(Engine, ElasticGasConservesEnergyAndMomentumOverAMillionCollisions) {
  auto init = make_initial_state<3>(500, number_density_for_packing_fraction<3>(0.1, 1.0), Placement::random, 1.0, 21);
  Engine<3, ConstantRestitution> e(init, ConstantRestitution(1.0));
  const double E0 = e.view().kinetic_energy();
  e.run(StopCondition::at_collisions(1000000));
  EXPECT_EQ(e.counters().collisions, 1000000u);
  EXPECT_NEAR(e.view().kinetic_energy() / E0 - 1.0, 0.0, 1e-10);
  const auto P = e.view().momentum();
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(P[k]), 1e-11);
  EXPECT_FALSE(e.check_overlaps().overlapping);
}

template <int D>
void run_and_check_overlaps(double phi, double r, Placement placement, std::size_t n) {
  auto init = make_initial_state<D>(n, number_density_for_packing_fraction<D>(phi, 1.0), placement, 1.0, 5);
  EngineOptions opt;
  opt.overlap_check_every = 5000;  // the debug option: throws on the first overlap
  Engine<D, ConstantRestitution> e(init, ConstantRestitution(r), {}, opt);
  e.run(StopCondition::at_tau(30));
  const OverlapReport o = e.check_overlaps();
  EXPECT_FALSE(o.overlapping) << "min distance " << o.min_distance;
  // Round-off leaves touching pairs within a few ulps of sigma, never measurably inside.
  EXPECT_GT(o.min_distance, 1.0 - 1e-12);
}

TEST(Engine, NoOverlapsDilute3D) {
  run_and_check_overlaps<3>(0.0105, 0.9, Placement::random, 2000);
}
TEST(Engine, NoOverlapsDense3D) {
  run_and_check_overlaps<3>(0.5, 0.95, Placement::lattice, 1000);
}
TEST(Engine, NoOverlapsDilute2D) {
  run_and_check_overlaps<2>(0.02, 0.8, Placement::random, 2000);
}
TEST(Engine, NoOverlapsDense2D) {
  run_and_check_overlaps<2>(0.6, 1.0, Placement::lattice, 1000);
}

TEST(Engine, OverlappingInitialStateIsRejected) {
  EXPECT_THROW((Engine<3, ConstantRestitution>(two_particles<3>({3, 5, 5}, {1, 0, 0}, {3.5, 5, 5}, {0, 0, 0}),
                                               ConstantRestitution(1.0))),
               std::invalid_argument);
  EXPECT_THROW(ConstantRestitution(0.0), std::invalid_argument);
  EXPECT_THROW(ConstantRestitution(1.5), std::invalid_argument);
}

// Observers are sampled right after the collision that makes tau reach the request, and at
// exactly the requested times.
TEST(Engine, ObserversAreCalledAtExactlyTheRequestedPoints) {
  auto init = make_initial_state<3>(333, 0.05, Placement::random, 1.0, 2);
  Engine<3, ConstantRestitution> e(init, ConstantRestitution(0.9));
  TemperatureObserver<3> by_tau(SampleSchedule::linear(Clock::tau, 0.0, 0.25, 8));
  TemperatureObserver<3> by_time(SampleSchedule::linear(Clock::time, 0.0, 0.4, 5));
  e.add_observer(by_tau);
  e.add_observer(by_time);
  e.run(StopCondition::at_tau(3.0));
  ASSERT_EQ(by_tau.samples().size(), 9u);
  for (std::size_t k = 0; k < 9; ++k) {
    const double want = 0.25 * static_cast<double>(k);
    const auto c = static_cast<std::uint64_t>(std::ceil(want * 333 / 2.0));
    EXPECT_EQ(by_tau.samples()[k].collisions, c);
    EXPECT_GE(by_tau.samples()[k].tau, want);
  }
  ASSERT_EQ(by_time.samples().size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(by_time.samples()[k].time, 0.4 * static_cast<double>(k));
}

// A run split in two (with observers attached in one half) equals the uninterrupted run bit for
// bit, and so does a run restored from a checkpoint.
template <class Rule>
void check_split_and_restore(Rule rule) {
  auto init = make_initial_state<3>(400, 0.05, Placement::random, 1.0, 9);
  EngineOptions opt;
  opt.reorder_events_per_particle = 3.0;  // reorders inside both halves
  Engine<3, Rule> whole(init, rule, {}, opt);
  whole.run(StopCondition::at_tau(12));
  whole.run(StopCondition::at_time(whole.time() + 2.5));

  Engine<3, Rule> split(init, rule, {}, opt);
  TemperatureObserver<3> obs(SampleSchedule::linear(Clock::time, 0.0, 0.1, 50));
  split.add_observer(obs);
  split.run(StopCondition::at_tau(4));
  split.run(StopCondition::at_time(split.time() + 0.77));
  const StateArrays middle = split.save_state();
  split.run(StopCondition::at_tau(12));
  split.run(StopCondition::at_time(split.time() + 2.5));
  expect_identical(whole.save_state(), split.save_state());

  Engine<3, Rule> restored(middle, rule, {}, opt);
  restored.run(StopCondition::at_tau(12));
  restored.run(StopCondition::at_time(restored.time() + 2.5));
  expect_identical(whole.save_state(), restored.save_state());
  EXPECT_GT(whole.counters().reorders, 2u);
}

TEST(Engine, StopContinueAndRestoreAreBitIdenticalConstantR) {
  check_split_and_restore(ConstantRestitution(0.8));
}
TEST(Engine, StopContinueAndRestoreAreBitIdenticalTC) {
  check_split_and_restore(TCModel(0.3, 1e-3));
}

// Three particles on a line with r below 7 - 4 sqrt(3) collapse [McNamara & Young, Phys. Fluids A
// 4, 496 (1992)]: the engine must stop with InelasticCollapse rather than hang.
InitialState<3> three_in_a_row() {
  InitialState<3> s;
  s.box.edge.fill(12.0);
  s.positions = {{3.0, 6, 6}, {4.01, 6, 6}, {5.02, 6, 6}};
  s.velocities = {{1.0, 0, 0}, {0, 0, 0}, {-0.2, 0, 0}};
  return s;
}

// The engine says what it saw, in the exception's fields and its message, and no advice: the run
// driver adds that (tests/md/run/test_ensemble.cpp).
TEST(Engine, InelasticCollapseIsDetected) {
  Engine<3, ConstantRestitution> e(three_in_a_row(), ConstantRestitution(0.05));
  try {
    e.run(StopCondition::at_time(50.0));
    FAIL() << "no collapse detected";
  } catch (const InelasticCollapse& c) {
    const InelasticCollapse::Details& d = c.details();
    EXPECT_GT(d.time, 0.0);
    EXPECT_LT(d.time, 50.0);
    EXPECT_LT(d.particle, 3u);
    EXPECT_EQ(std::string(c.what()), InelasticCollapse::describe(d));
    EXPECT_EQ(std::string(c.what()).find("TC model"), std::string::npos) << c.what();
  }
}

TEST(Engine, TCModelPreventsCollapse) {
  Engine<3, TCModel> e(three_in_a_row(), TCModel(0.05, 1e-3));
  EXPECT_NO_THROW(e.run(StopCondition::at_time(50.0)));
  EXPECT_GT(e.counters().collisions, 2u);
  EXPECT_FALSE(e.check_overlaps().overlapping);
}

}  // namespace
}  // namespace haff::md
