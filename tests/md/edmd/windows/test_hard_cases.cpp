// Hard cases of the windowed engine, each against the brute-force reference: a very fast
// particle (re-box events), a particle at rest, a grid of exactly 3 cells per axis, a gas cooled
// by 10^6 in temperature (the window grows), and contacts exactly at window boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/md/edmd/windows/windows_test_support.hpp"

namespace haff::md::windows {
namespace {

using testing::CollisionLog;
using testing::expect_same_as_reference;

// Three particles on a line with r below 7 - 4 sqrt(3) collapse (the cell engine's test in
// tests/md/edmd/test_engine.cpp): the windowed engine stops with InelasticCollapse too.
TEST(WindowsHardCases, InelasticCollapseIsDetected) {
  InitialState<3> s;
  s.box.edge.fill(12.0);
  s.positions = {{3.0, 6, 6}, {4.01, 6, 6}, {5.02, 6, 6}};
  s.velocities = {{1.0, 0, 0}, {0, 0, 0}, {-0.2, 0, 0}};
  Engine<3, ConstantRestitution> e(s, ConstantRestitution(0.05));
  try {
    e.run(StopCondition::at_time(50.0));
    FAIL() << "no collapse detected";
  } catch (const InelasticCollapse& c) {
    EXPECT_LT(c.details().particle, 3u);
    EXPECT_LT(c.details().time, 50.0);
  }
}

// One particle 20x faster than the rms speed covers many boxes per window: every box ends in a
// re-box event, and the pairs must still be the reference's.
TEST(WindowsHardCases, VeryFastParticle) {
  for (const int d : {2, 3}) {
    std::uint64_t reboxes = 0;
    if (d == 3) {
      auto init = make_initial_state<3>(500, 0.02, Placement::random, 1.0, 21);
      for (double& c : init.velocities[0]) c *= 20.0;
      expect_same_as_reference<3>(init, ConstantRestitution(0.9), 5000, {}, &reboxes);
    } else {
      auto init = make_initial_state<2>(500, 0.02, Placement::random, 1.0, 22);
      for (double& c : init.velocities[0]) c *= 20.0;
      expect_same_as_reference<2>(init, ConstantRestitution(0.9), 5000, {}, &reboxes);
    }
    EXPECT_GT(reboxes, 10u) << "the fast particle did not leave its boxes (d = " << d << ")";
  }
}

// A particle at rest is in one cell and sweeps no volume; it is found by the others' boxes.
TEST(WindowsHardCases, ParticleAtRest) {
  auto init = make_initial_state<3>(500, 0.02, Placement::random, 1.0, 23);
  init.velocities[0] = {0.0, 0.0, 0.0};
  expect_same_as_reference<3>(init, ConstantRestitution(0.9), 5000);
  // The particle at rest takes part (the test is not vacuous).
  BruteForceReference<3, ConstantRestitution> ref(init, ConstantRestitution(0.9));
  ref.run_collisions(5000);
  EXPECT_TRUE(std::any_of(ref.log().begin(), ref.log().end(), [](const auto& c) { return c.a == 0; }));
}

// Exactly 3 cells per axis: boxes wrap around to cover all cells of an axis.
TEST(WindowsHardCases, ThreeCellsPerAxis) {
  const auto init = make_initial_state<3>(500, 0.02, Placement::random, 1.0, 24);
  WindowOptions o;
  o.cell_edge = init.box.edge[0] / 3.0 * (1.0 - 1e-6);
  {
    Engine<3, ConstantRestitution> e(init, ConstantRestitution(0.9), {}, {}, o);
    ASSERT_EQ(e.swept_grid().count()[0], 3);
    ASSERT_EQ(e.swept_grid().count()[2], 3);
  }
  expect_same_as_reference<3>(init, ConstantRestitution(0.9), 5000, o);
  const auto init2 = make_initial_state<2>(300, 0.02, Placement::random, 1.0, 25);
  WindowOptions o2;
  o2.cell_edge = init2.box.edge[0] / 3.0 * (1.0 - 1e-6);
  expect_same_as_reference<2>(init2, ConstantRestitution(0.9), 3000, o2);
}

// Cooling by 10^6 in T: windows follow T and grow by 10^3.
TEST(WindowsHardCases, GasCooledByAMillionInTemperature) {
  const auto init = make_initial_state<3>(300, 0.02, Placement::random, 1.0, 26);
  expect_same_as_reference<3>(init, TCModel(0.3, 1e-5), 10000);
  Engine<3, TCModel> e(init, TCModel(0.3, 1e-5));
  const double w0 = e.scheme_stats().window_length;
  const double T0 = e.view().temperature();
  e.run(StopCondition::at_collisions(10000));
  const double cooled = T0 / e.view().temperature();
  ASSERT_GT(cooled, 1e6) << "the gas did not cool enough for this test";
  // W ~ T^(-1/2): at least the factor of the cooling's square root, within round-off.
  EXPECT_GT(e.scheme_stats().window_length / w0, 0.5 * std::sqrt(cooled));
}

// Two disks head on whose contact time is exactly the window length (and one ulp either side):
// the contact belongs to the next window when it is at the end, and is found either way.
TEST(WindowsHardCases, ContactExactlyAtWindowBoundary) {
  InitialState<3> init;
  init.box.edge.fill(20.0);
  init.positions = {{2.0, 5.0, 5.0}, {5.0, 5.3, 5.0}};
  init.velocities = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  // The contact time with this arithmetic.
  Body<3> a, b;
  a.x = init.positions[0];
  a.v = init.velocities[0];
  b.x = init.positions[1];
  b.v = init.velocities[1];
  const Vec<3> inverse{1.0 / 20.0, 1.0 / 20.0, 1.0 / 20.0};
  const double tc = pair_contact_time<3>(a, b, 0.0, 100.0, init.box, inverse, 1.0);
  ASSERT_GT(tc, 1.0);
  ASSERT_LT(tc, 1.1);
  for (const double w : {tc, std::nextafter(tc, 0.0), std::nextafter(tc, 10.0), tc / 2.0, tc / 3.0}) {
    WindowOptions o;
    o.window = w;
    Engine<3, ConstantRestitution> e(init, ConstantRestitution(1.0), {}, {}, o);
    CollisionLog<3> log;
    e.add_observer(log);
    e.run(StopCondition::at_time(3.0));
    ASSERT_EQ(log.log.size(), 1u) << "window " << w;
    EXPECT_EQ(log.log[0].t, tc) << "window " << w;
  }
}

// An exactly tangent pair (impact parameter sigma) never collides, in any window.
TEST(WindowsHardCases, TangentPairDoesNotCollide) {
  InitialState<2> init;
  init.box.edge.fill(20.0);
  init.positions = {{2.0, 5.0}, {6.0, 6.0}};
  init.velocities = {{1.0, 0.0}, {-1.0, 0.0}};
  WindowOptions o;
  o.window = 1.0;
  Engine<2, ConstantRestitution> e(init, ConstantRestitution(1.0), {}, {}, o);
  e.run(StopCondition::at_time(4.0));
  EXPECT_EQ(e.counters().collisions, 0u);
  EXPECT_EQ(e.view().velocity(0)[0], 1.0);
}

}  // namespace
}  // namespace haff::md::windows
