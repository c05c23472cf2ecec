#pragma once
// Helpers shared by the engine tests.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <variant>

#include "md/common/state_arrays.hpp"
#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"

namespace haff::md::testing {

// Bit-for-bit equality of two saved states (same names, same bytes).
inline void expect_identical(const StateArrays& a, const StateArrays& b) {
  ASSERT_EQ(a.entries().size(), b.entries().size());
  for (std::size_t k = 0; k < a.entries().size(); ++k) {
    const auto& x = a.entries()[k];
    const auto& y = b.entries()[k];
    ASSERT_EQ(x.name, y.name);
    ASSERT_EQ(x.values.index(), y.values.index()) << x.name;
    std::visit(
        [&](const auto& vx) {
          const auto& vy = std::get<std::decay_t<decltype(vx)>>(y.values);
          ASSERT_EQ(vx.size(), vy.size()) << x.name;
          // memcmp must not see the null data() of an empty vector.
          if (!vx.empty()) {
            EXPECT_EQ(std::memcmp(vx.data(), vy.data(), vx.size() * sizeof(vx[0])), 0)
                << "entry " << x.name << " differs";
          }
        },
        x.values);
  }
}

template <int D>
InitialState<D> two_particles(const Vec<D>& x1, const Vec<D>& v1, const Vec<D>& x2, const Vec<D>& v2, double L = 10) {
  InitialState<D> s;
  s.box.edge.fill(L);
  s.positions = {x1, x2};
  s.velocities = {v1, v2};
  return s;
}

}  // namespace haff::md::testing
