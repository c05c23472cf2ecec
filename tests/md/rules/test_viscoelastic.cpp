// The viscoelastic rule (md/rules/viscoelastic.hpp): the restitution it gives each impact, its TC
// model, its state, and the engine with it: the impulse, checkpoint identity, and inelastic
// collapse (avoided where constant r collapses, still detected, and removed by the TC model).
#include <gtest/gtest.h>

#include <cmath>

#include "md/edmd/engine.hpp"
#include "md/observers/temperature.hpp"
#include "md/rules/rule.hpp"
#include "md/rules/viscoelastic.hpp"
#include "tests/support/engine_test_support.hpp"
#include "theory/closed_form/viscoelastic_table.hpp"

namespace haff::md {
namespace {

using testing::expect_identical;
using testing::two_particles;
namespace cf = theory::closed_form;

static_assert(CollisionRule<ViscoelasticRestitution>);

TEST(ViscoelasticRule, RestitutionIsTheTabulatedLawOfTheImpactSpeed) {
  const ViscoelasticRestitution rule(0.3);
  for (double v : {1e-8, 1e-3, 0.1, 1.0, 7.5, 300.0}) {
    const double want = cf::viscoelastic_restitution_table()(0.3 * std::pow(v, 0.2));
    EXPECT_NEAR(rule.restitution_at_speed(v), want, 1e-14) << v;
    EXPECT_EQ(rule.restitution_at_speed(-v), rule.restitution_at_speed(v)) << v;
    // Against the ODE itself, to the table's accuracy.
    EXPECT_NEAR(rule.restitution_at_speed(v), cf::viscoelastic_restitution_exact(0.3 * std::pow(v, 0.2)), 1e-11) << v;
  }
}

TEST(ViscoelasticRule, SlowImpactsAreNearlyElasticAndFastOnesLessSo) {
  const ViscoelasticRestitution rule(0.5);
  EXPECT_EQ(rule.restitution_at_speed(0.0), 1.0);
  EXPECT_GT(rule.restitution_at_speed(1e-12), 0.996);  // 1 - C1 * 0.5 * 1e-12^(1/5) = 0.9964
  double previous = 1.0;
  for (double v = 1e-10; v < 1e4; v *= 1.5) {
    const double r = rule.restitution_at_speed(v);
    EXPECT_LT(r, previous) << v;
    EXPECT_GT(r, 0.0) << v;
    previous = r;
  }
  // b = 0 is elastic at every speed.
  const ViscoelasticRestitution elastic(0.0);
  for (double v : {1e-6, 1.0, 1e3}) EXPECT_EQ(elastic.restitution_at_speed(v), 1.0);
}

TEST(ViscoelasticRule, TCModelMakesRepeatedCollisionsElastic) {
  ViscoelasticRestitution rule(0.5, 1e-3);
  rule.resize(3);
  const double r = rule.restitution_at_speed(1.0);
  EXPECT_EQ(rule.restitution(0, 1, 1.0, -1.0), r);
  rule.on_collision(0, 1, 1.0);
  EXPECT_EQ(rule.restitution(1, 2, 1.0 + 5e-4, -1.0), 1.0);
  EXPECT_EQ(rule.restitution(0, 2, 1.0 + 2e-3, -1.0), r);
  EXPECT_EQ(rule.restitution(2, 1, 1.0 + 2e-3, -1.0), r);
  // Without the TC model an immediate second collision is inelastic too.
  ViscoelasticRestitution no_tc(0.5);
  no_tc.resize(2);
  no_tc.on_collision(0, 1, 1.0);
  EXPECT_EQ(no_tc.restitution(0, 1, 1.0, -1.0), r);
}

// The rule words its preconditions by the quantity (the configuration names the keys first).
TEST(ViscoelasticRule, RefusesBadParametersNamingTheQuantity) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([] { ViscoelasticRestitution(-0.1); }).find("material constant b"), std::string::npos);
  EXPECT_NE(message([] { ViscoelasticRestitution(std::nan("")); }).find("material constant b"), std::string::npos);
  EXPECT_NE(message([] { ViscoelasticRestitution(0.1, -1.0); }).find("TC duration t_c"), std::string::npos);
  ViscoelasticRestitution rule(0.2);
  EXPECT_NE(message([&] { rule.set_restitution(0.8); }).find("no constant restitution r"), std::string::npos);
  rule.set_restitution(1.0);  // the elastic equilibration
  EXPECT_EQ(rule.material_constant(), 0.0);
  EXPECT_EQ(rule.restitution_at_speed(2.0), 1.0);
}

TEST(ViscoelasticRule, StateSurvivesSaveLoadPermuteAndClockShift) {
  ViscoelasticRestitution rule(0.25, 0.01);
  rule.resize(3);
  rule.on_collision(0, 2, 4.0);
  rule.shift_time(3.0);     // the collision now happened at t = 1
  rule.permute({2, 0, 1});  // new 0 is old 2, new 1 is old 0
  EXPECT_EQ(rule.restitution(0, 2, 1.005, -1.0), 1.0);
  EXPECT_EQ(rule.restitution(1, 2, 1.005, -1.0), 1.0);
  EXPECT_LT(rule.restitution(2, 2, 1.005, -1.0), 1.0);
  StateArrays s;
  rule.save(s);
  ViscoelasticRestitution restored;
  restored.resize(3);
  restored.load(s, 3);
  EXPECT_EQ(restored.material_constant(), 0.25);
  EXPECT_EQ(restored.contact_duration(), 0.01);
  for (std::uint32_t i = 0; i < 3; ++i)
    EXPECT_EQ(restored.restitution(i, i, 1.005, -2.0), rule.restitution(i, i, 1.005, -2.0)) << i;
}

// Head-on impact at relative speed 2: the relative velocity reverses with the factor r(2), and the
// engine's energy-loss counter holds (1 - r^2)/4 m v_n^2.
TEST(ViscoelasticRule, EngineAppliesTheSpeedDependentImpulse) {
  const ViscoelasticRestitution rule(0.4);
  Engine<3, ViscoelasticRestitution> e(two_particles<3>({3, 5, 5}, {1, 0, 0}, {6, 5, 5}, {-1, 0, 0}), rule);
  e.run(StopCondition::at_collisions(1));
  const double r = rule.restitution_at_speed(2.0);
  const auto v = e.view();
  const std::size_t a = v.id(0) == 0 ? 0 : 1;
  EXPECT_NEAR(v.velocity(1 - a)[0] - v.velocity(a)[0], 2.0 * r, 1e-15);
  EXPECT_NEAR(e.counters().energy_loss, 0.25 * (1.0 - r * r) * 4.0, 1e-15);
  // A slower impact loses relatively less.
  Engine<3, ViscoelasticRestitution> slow(two_particles<3>({3, 5, 5}, {0.01, 0, 0}, {6, 5, 5}, {-0.01, 0, 0}), rule);
  slow.run(StopCondition::at_collisions(1));
  const auto w = slow.view();
  const std::size_t b = w.id(0) == 0 ? 0 : 1;
  EXPECT_GT((w.velocity(1 - b)[0] - w.velocity(b)[0]) / 0.02, r + 0.1);
}

// A cooling viscoelastic gas split in two runs (with reorders and an observer in one) and restored
// from a checkpoint equals the uninterrupted run bit for bit: the rule's per-particle state follows
// the particles.
TEST(ViscoelasticRule, StopContinueAndRestoreAreBitIdentical) {
  auto init = make_initial_state<3>(400, 0.05, Placement::random, 1.0, 9);
  EngineOptions opt;
  opt.reorder_events_per_particle = 3.0;
  const ViscoelasticRestitution rule(0.3, 1e-3);
  Engine<3, ViscoelasticRestitution> whole(init, rule, {}, opt);
  whole.run(StopCondition::at_tau(12));
  Engine<3, ViscoelasticRestitution> split(init, rule, {}, opt);
  TemperatureObserver<3> obs(SampleSchedule::linear(Clock::time, 0.0, 0.1, 50));
  split.add_observer(obs);
  split.run(StopCondition::at_tau(4));
  const StateArrays middle = split.save_state();
  split.run(StopCondition::at_tau(12));
  expect_identical(whole.save_state(), split.save_state());
  Engine<3, ViscoelasticRestitution> restored(middle, ViscoelasticRestitution(), {}, opt);
  restored.run(StopCondition::at_tau(12));
  expect_identical(whole.save_state(), restored.save_state());
  EXPECT_GT(whole.counters().reorders, 2u);
  EXPECT_LT(whole.view().kinetic_energy(), init.velocities.size() * 1.5 * 0.9);
}

// Three particles on a line collapse for constant r below 7 - 4 sqrt(3) = 0.072 [McNamara & Young,
// Phys. Fluids A 4, 496 (1992)], the set-up of tests/md/edmd/test_engine.cpp.
InitialState<3> three_in_a_row() {
  InitialState<3> s;
  s.box.edge.fill(12.0);
  s.positions = {{3.0, 6, 6}, {4.01, 6, 6}, {5.02, 6, 6}};
  s.velocities = {{1.0, 0, 0}, {0, 0, 0}, {-0.2, 0, 0}};
  return s;
}

// b with r(first impact at speed 1) = 0.05: constant r = 0.05 collapses, but the viscoelastic
// restitution rises towards 1 as the impacts soften, and the three separate after a few collisions.
TEST(ViscoelasticRule, SofteningImpactsAvoidTheCollapseOfConstantR) {
  double lo = 1.0, hi = 100.0;  // bisection for r(b) = 0.05 at v_n = 1
  for (int k = 0; k < 60; ++k) {
    const double mid = std::sqrt(lo * hi);
    (ViscoelasticRestitution(mid).restitution_at_speed(1.0) > 0.05 ? lo : hi) = mid;
  }
  const ViscoelasticRestitution rule(lo);
  ASSERT_NEAR(rule.restitution_at_speed(1.0), 0.05, 1e-9);
  Engine<3, ConstantRestitution> constant(three_in_a_row(), ConstantRestitution(0.05));
  EXPECT_THROW(constant.run(StopCondition::at_time(50.0)), InelasticCollapse);
  Engine<3, ViscoelasticRestitution> e(three_in_a_row(), rule);
  EXPECT_NO_THROW(e.run(StopCondition::at_time(50.0)));
  EXPECT_GT(e.counters().collisions, 2u);
  EXPECT_LT(e.counters().collisions, 100u);
  EXPECT_FALSE(e.check_overlaps().overlapping);
}

// Collapse detection keeps working: a dense disk gas (packing fraction 0.6, lattice start) with
// strong damping (b = 10, r ~ 0.03 at the thermal speed) collapses within a few hundred collisions
// and the engine stops with InelasticCollapse; the TC model on top of the same rule (t_c = 1e-3,
// ~1e-3 of the mean time between collisions) removes the collapse, and so does mild damping.
TEST(ViscoelasticRule, DenseCollapseIsDetectedAndTheTCModelRemovesIt) {
  const auto init =
      make_initial_state<2>(1000, number_density_for_packing_fraction<2>(0.6, 1.0), Placement::lattice, 1.0, 3);
  Engine<2, ViscoelasticRestitution> collapsing(init, ViscoelasticRestitution(10.0));
  EXPECT_THROW(collapsing.run(StopCondition::at_tau(50)), InelasticCollapse);
  EXPECT_LT(collapsing.counters().collisions, 25'000u);
  Engine<2, ViscoelasticRestitution> with_tc(init, ViscoelasticRestitution(10.0, 1e-3));
  EXPECT_NO_THROW(with_tc.run(StopCondition::at_tau(50)));
  EXPECT_FALSE(with_tc.check_overlaps().overlapping);
  Engine<2, ViscoelasticRestitution> mild(init, ViscoelasticRestitution(1.0));
  EXPECT_NO_THROW(mild.run(StopCondition::at_tau(50)));
}

}  // namespace
}  // namespace haff::md
