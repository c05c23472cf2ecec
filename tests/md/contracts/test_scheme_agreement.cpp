// Both event-driven schemes are exact, so on the same tiny system they give the same collisions:
// every rule with every thermostat, in 3D and 2D, built through the run driver's SolverOps from
// the same configuration but for engine.scheme (as DynamO's test runs every scheduler with every
// sorter). The cell engine moves positions at cell crossings and the windowed engine never does,
// so their round-off differs and, growing about 20x per collision of a particle, would reorder
// collisions eventually (tests/md/edmd/windows/test_exactness.cpp measures how long the sequences
// agree at N = 2000). The first 2N collisions, about four per particle, are asked to be the same
// pairs in the same order. Their times are asked to agree to 1e-9 (1 + t) over the first N
// collisions (measured: at most 3e-12 (1 + t) over the 24 cases) and to 1e-7 (1 + t) over the
// next N, where the round-off has grown by three orders more (measured: at most 1.4e-9 (1 + t),
// 3D, white noise). A rule applied differently by one scheme, even by 1e-6 in r, moves the next
// collision of the pair by far more than the first bound.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "md/common/type_list.hpp"
#include "md/config/load.hpp"
#include "md/rules/rule_list.hpp"
#include "md/run/solvers.hpp"
#include "md/run/windows_solver.hpp"
#include "md/thermostats/thermostat_list.hpp"
#include "tests/md/edmd/windows/windows_test_support.hpp"

namespace haff::md::contracts {
namespace {

constexpr std::size_t particles = 64;

template <int D, class Rule, class Thermostat>
struct SchemePair {
  static constexpr int dimension = D;
  using Cells = Engine<D, Rule, Thermostat>;
  using Windows = windows::Engine<D, Rule, Thermostat>;
};

std::string tiny_toml(int d, const std::string& scheme, const std::string& rule, const std::string& thermostat) {
  std::string t = "[system]\nd = " + std::to_string(d) + "\nN = " + std::to_string(particles) +
                  "\nn = " + (d == 3 ? "0.05" : "0.1") + "\nseed = 3\n[production]\ntau_max = 10.0\nrule = \"" + rule +
                  "\"\n";
  t += rule == "viscoelastic" ? "viscoelastic_b = 0.3\n" : "r = 0.8\n";
  if (rule == "tc") t += "t_c = 0.001\n";
  if (rule == "rough") t += "beta = 0.4\n";
  t += "[thermostat]\nkind = \"" + thermostat + "\"\n";
  if (thermostat != "none") t += "A = 0.01\n";
  if (thermostat != "none" && rule == "viscoelastic") t += "dt = 0.05\n";  // its default needs a constant r
  t += "[engine]\nscheme = \"" + scheme + "\"\n";
  return t;
}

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

#define HAFF_TEST_PAIR_OF_THERMOSTAT(T, D, R) , SchemePair<D, R, T<D>>
#define HAFF_TEST_PAIRS_OF_RULE(R, D, ...) HAFF_MD_THERMOSTATS(HAFF_TEST_PAIR_OF_THERMOSTAT, D, R)
using AllPairs = DropLeadingVoid<
    TypeList<void HAFF_MD_RULES(HAFF_TEST_PAIRS_OF_RULE, 3) HAFF_MD_RULES(HAFF_TEST_PAIRS_OF_RULE, 2)>>::type;
#undef HAFF_TEST_PAIRS_OF_RULE
#undef HAFF_TEST_PAIR_OF_THERMOSTAT
template <class List>
struct AsGoogleTestTypes;
template <class... Ts>
struct AsGoogleTestTypes<TypeList<Ts...>> {
  using type = ::testing::Types<Ts...>;
};
TYPED_TEST_SUITE(SchemeAgreement, AsGoogleTestTypes<AllPairs>::type);

TYPED_TEST(SchemeAgreement, SameFirstCollisionsOnATinySystem) {
  using P = TypeParam;
  constexpr int D = P::dimension;
  const std::string rule = P::Cells::rule_type::name, thermostat = P::Cells::thermostat_type::name;
  const auto cells = config::load_string(tiny_toml(D, "cells", rule, thermostat), "cells.toml").config;
  const auto windowed = config::load_string(tiny_toml(D, "windows", rule, thermostat), "windows.toml").config;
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
