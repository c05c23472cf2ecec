// The windowed engine reproduces the brute-force reference with the same arithmetic bit for bit,
// and the cell engine (other arithmetic) pair for pair while round-off allows.
#include <gtest/gtest.h>

#include "tests/md/edmd/windows/windows_test_support.hpp"

namespace haff::md::windows {
namespace {

using testing::CollisionLog;
using testing::expect_same_as_reference;
using testing::first_difference;

// N = 2000 at the paper's density, inelastic: 10^5 collisions (50 per particle) identical.
TEST(WindowsExactness, SameCollisionsAsReference3DInelastic) {
  const auto init = make_initial_state<3>(2000, 0.02, Placement::random, 1.0, 7);
  expect_same_as_reference<3>(init, ConstantRestitution(0.9), 100000);
}

TEST(WindowsExactness, SameCollisionsAsReference2DElastic) {
  const auto init = make_initial_state<2>(2000, 0.02, Placement::random, 1.0, 8);
  expect_same_as_reference<2>(init, ConstantRestitution(1.0), 30000);
}

// Dense (phi = 0.3) with the TC model: windows hold few collisions per particle there.
TEST(WindowsExactness, SameCollisionsAsReferenceDenseTC) {
  const auto init =
      make_initial_state<3>(1000, number_density_for_packing_fraction<3>(0.3, 1.0), Placement::lattice, 1.0, 9);
  expect_same_as_reference<3>(init, TCModel(0.8, 1e-3), 30000);
  const auto init2 =
      make_initial_state<2>(1000, number_density_for_packing_fraction<2>(0.3, 1.0), Placement::random, 1.0, 10);
  expect_same_as_reference<2>(init2, TCModel(0.8, 1e-3), 20000);
}

// Windows of other lengths and other cells change which pairs are tested when, never the result.
TEST(WindowsExactness, ResultDoesNotDependOnWindowOrCells) {
  const auto init = make_initial_state<3>(1000, 0.02, Placement::random, 1.0, 11);
  for (const double w : {0.05, 0.5, 2.0}) {
    WindowOptions o;
    o.window_mean_free_times = w;
    o.cell_edge = 2.0 + w;
    expect_same_as_reference<3>(init, ConstantRestitution(0.9), 10000, o);
  }
}

// The cell engine moves positions at crossings, so its round-off differs and, growing about 20x
// per collision, eventually reorders collisions. Until then the pairs are the same and in the same
// order, with times that differ by the amplified round-off (measured up to ~1e-7 over the
// stretch; the bound 1e-5 (1 + t) is far below a mean free time, ~7). Measured (seeds 12-14, N = 2000): the pairs agree
// over 2800-4100 collisions at n = 0.02 (2D and 3D) and 22000-31000 at phi = 0.3; the test asks for N (two collisions
// per particle). Beyond that stretch the statistics are checked (test_invariants.cpp).
template <int D>
void expect_same_as_cell_engine(std::size_t n, double density, std::uint64_t seed, Placement placement) {
  const auto init = make_initial_state<D>(n, density, placement, 1.0, seed);
  md::Engine<D, ConstantRestitution> cells(init, ConstantRestitution(0.9));
  Engine<D, ConstantRestitution> windows(init, ConstantRestitution(0.9));
  CollisionLog<D> a, b;
  cells.add_observer(a);
  windows.add_observer(b);
  const std::uint64_t stretch = n;
  cells.run(StopCondition::at_collisions(stretch));
  windows.run(StopCondition::at_collisions(stretch));
  ASSERT_EQ(first_difference(a.log, b.log, false), stretch);
  for (std::size_t k = 0; k < stretch; ++k) EXPECT_NEAR(a.log[k].t, b.log[k].t, 1e-5 * (1.0 + a.log[k].t)) << k;
}

TEST(WindowsExactness, SameCollisionsAsCellEngineWhileRoundOffAllows) {
  expect_same_as_cell_engine<3>(2000, 0.02, 12, Placement::random);
  expect_same_as_cell_engine<2>(2000, 0.02, 13, Placement::random);
  expect_same_as_cell_engine<3>(2000, number_density_for_packing_fraction<3>(0.3, 1.0), 14, Placement::lattice);
}

}  // namespace
}  // namespace haff::md::windows
