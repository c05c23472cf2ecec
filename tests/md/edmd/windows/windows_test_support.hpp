#pragma once
// Helpers of the windowed engine's tests: a collision log observer and the comparison of two
// collision sequences.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "md/edmd/instances.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/edmd/windows/reference.hpp"
#include "md/init/initial_state.hpp"

namespace haff::md::windows::testing {

struct Logged {
  double t;
  std::uint32_t a, b;  // identities, a < b
};

// Records every collision by identity.
template <int D>
class CollisionLog : public Observer<D> {
 public:
  [[nodiscard]] bool wants_collisions() const override { return true; }
  void sample(const View<D>&, Clock) override {}
  void on_collision(const CollisionEvent<D>& c) override {
    log.push_back(Logged{c.t, std::min(c.id_i, c.id_j), std::max(c.id_i, c.id_j)});
  }
  std::vector<Logged> log;
};

// Index of the first collision whose pair differs (or, with `bits`, whose time differs in any
// bit); the common length when none does.
template <class A, class B>
std::size_t first_difference(const std::vector<A>& a, const std::vector<B>& b, bool bits) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (a[k].a != b[k].a || a[k].b != b[k].b) return k;
    if (bits && std::bit_cast<std::uint64_t>(a[k].t) != std::bit_cast<std::uint64_t>(b[k].t)) return k;
  }
  return n;
}

// The windowed engine from `init` against the brute-force reference: the first `collisions`
// collisions are the same pairs in the same order at bit-identical times, and the final
// velocities are bit-identical. Returns the engine for further checks.
template <int D, class Rule>
void expect_same_as_reference(const InitialState<D>& init, const Rule& rule, std::uint64_t collisions,
                              const WindowOptions& w = {}, std::uint64_t* reboxes = nullptr) {
  BruteForceReference<D, Rule> ref(init, rule);
  ref.run_collisions(collisions);
  Engine<D, Rule> e(init, rule, {}, {}, w);
  CollisionLog<D> log;
  e.add_observer(log);
  e.run(StopCondition::at_collisions(collisions));
  ASSERT_EQ(log.log.size(), collisions);
  ASSERT_EQ(ref.log().size(), collisions);
  const std::size_t k = first_difference(log.log, ref.log(), true);
  ASSERT_EQ(k, collisions) << "collision " << k << ": engine (" << log.log[k].a << ", " << log.log[k].b << ") at "
                           << log.log[k].t << ", reference (" << ref.log()[k].a << ", " << ref.log()[k].b << ") at "
                           << ref.log()[k].t;
  const std::vector<double> v = e.view().velocities_by_id();
  for (std::size_t i = 0; i < init.positions.size(); ++i)
    for (int c = 0; c < D; ++c)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(v[D * i + c]), std::bit_cast<std::uint64_t>(ref.bodies()[i].v[c]))
          << "velocity of particle " << i;
  if (reboxes != nullptr) *reboxes = e.scheme_stats().reboxes;
}

}  // namespace haff::md::windows::testing
