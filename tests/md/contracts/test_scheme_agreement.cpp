// Both event-driven schemes are exact, so on the same tiny system they give the same collisions:
// every rule with every thermostat, in 3D and 2D, built through the run driver's SolverOps from
// a contract case's configuration (solver_cases.hpp, the rules' and thermostats' example keys) at
// N = 64, the same but for engine.scheme (as DynamO's test runs every scheduler with every
// sorter). The cell engine moves positions at cell crossings and the windowed engine never does,
// so their round-off differs and, growing about 20x per collision of a particle, would reorder
// collisions eventually (tests/md/edmd/windows/test_exactness.cpp measures how long the sequences
// agree at N = 2000). The first 2N collisions, about four per particle, are asked to be the same
// pairs in the same order. Their times are asked to agree to 1e-9 (1 + t) over the first N
// collisions (measured: at most 3e-13 (1 + t) over the 24 cases) and to 1e-7 (1 + t) over the
// next N, where the round-off has grown by about three orders (measured: at most 2e-10 (1 + t)).
// At N = 400 the second bound would be too close (measured 4e-8): the system stays tiny. A
// normal impulse 1e-6 too large in one scheme reorders or moves collisions in every case.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "md/run/solvers.hpp"
#include "md/run/windows_solver.hpp"
#include "tests/md/contracts/solver_cases.hpp"
#include "tests/md/edmd/windows/windows_test_support.hpp"

namespace haff::md::contracts {
namespace {

constexpr std::size_t particles = 64;

// A contract case's configuration (solver_cases.hpp) on a tiny system, for the cell engine and for
// the windowed one.
template <int D, class Solver, class Rule, class Thermostat>
struct SchemePair {
  using Cells = typename CellEngine::template type<D, Rule, Thermostat>;
  using Windows = typename WindowedEngine::template type<D, Rule, Thermostat>;
  template <class Scheme>
  static config::RunConfig config() {
    return config::load_string(case_toml<D, Scheme, Rule, Thermostat>(particles), "agreement.toml").config;
  }
};

// The scheme's production run from the realisation's initial state (no equilibration).
template <class Sim>
std::vector<windows::testing::Logged> first_collisions(const config::RunConfig& c, std::uint64_t count) {
  using Ops = run::SolverOps<Sim>;
  auto sim = Ops::build(c, 0);
  Ops::start_production(*sim, c);
  sim->start_thermostat();
  windows::testing::CollisionLog<Sim::dimension> log;
  sim->add_observer(log);
  sim->run(StopCondition::at_collisions(count));
  EXPECT_EQ(log.log.size(), count);
  return log.log;
}

template <class P>
class SchemeAgreement : public ::testing::Test {};

// Every rule with every thermostat, in 3D and in 2D.
using AllPairs = Join<Product<3, CellEngine, Rules<3>, Thermostats<3>, SchemePair>::type,
                      Product<2, CellEngine, Rules<2>, Thermostats<2>, SchemePair>::type>::type;
TYPED_TEST_SUITE(SchemeAgreement, AsGoogleTestTypes<AllPairs>::type);

TYPED_TEST(SchemeAgreement, SameFirstCollisionsOnATinySystem) {
  using P = TypeParam;
  const config::RunConfig cells = P::template config<CellEngine>(), windowed = P::template config<WindowedEngine>();
  ASSERT_FALSE(run::uses_windows(cells));
  ASSERT_TRUE(run::uses_windows(windowed));
  const std::uint64_t count = 2 * particles;
  const auto a = first_collisions<typename P::Cells>(cells, count);
  const auto b = first_collisions<typename P::Windows>(windowed, count);
  ASSERT_EQ(windows::testing::first_difference(a, b, false), count);
  for (std::size_t k = 0; k < count; ++k) {
    const double tolerance = (k < particles ? 1e-9 : 1e-7) * (1.0 + a[k].t);
    EXPECT_NEAR(a[k].t, b[k].t, tolerance) << "collision " << k;
  }
}

}  // namespace
}  // namespace haff::md::contracts
