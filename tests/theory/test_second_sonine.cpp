// The second Sonine approximation (theory/second_sonine.hpp) against its derivation
// (theory/derivations/second_sonine.py prints the values used here) and its limits.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "theory/second_sonine.hpp"
#include "theory/sonine.hpp"

namespace haff::theory {
namespace {

// The a3-free parts of the moments are the first-Sonine ones, so dropping the sixth-moment balance
// gives van Noije & Ernst's a2 exactly.
TEST(SecondSonine, ContainsTheFirstSonineMoments) {
  for (int d : {2, 3})
    for (double r : {0.3, 0.8, 0.95}) {
      const auto m = second_sonine_moments(d, r);
      const auto f = collision_moment_coefficients(d, r);
      EXPECT_DOUBLE_EQ(m.mu2[0], f.mu2[0]);
      EXPECT_DOUBLE_EQ(m.mu2[1], f.mu2[1]);
      EXPECT_DOUBLE_EQ(m.mu4[0], f.mu4[0]);
      EXPECT_NEAR(m.mu4[1], f.mu4[1], 1e-14);
      for (auto state : {SonineState::homogeneous_cooling, SonineState::white_noise}) {
        const double k4 = d + 2.0;
        const double lin = state == SonineState::homogeneous_cooling
                               ? -(m.mu4[0] - k4 * m.mu2[0]) / (m.mu4[1] - k4 * (m.mu2[1] + m.mu2[0]))
                               : -(m.mu4[0] - k4 * m.mu2[0]) / (m.mu4[1] - k4 * m.mu2[1]);
        EXPECT_NEAR(lin, a2_linear(d, r, state), 1e-14);
      }
    }
}

// Values printed by the derivation script (6 digits).
TEST(SecondSonine, ReproducesTheDerivation) {
  const struct {
    int d;
    double r;
    SonineState state;
    double a2, a3;
  } cases[] = {
      {3, 0.8, SonineState::homogeneous_cooling, -0.014082, -0.004730},
      {3, 0.95, SonineState::homogeneous_cooling, -0.010342, -0.002297},
      {3, 0.8, SonineState::white_noise, -0.009384, -0.003212},
      {2, 0.8, SonineState::homogeneous_cooling, -0.025507, -0.010357},
      {2, 0.9, SonineState::white_noise, -0.021316, -0.006141},
  };
  for (const auto& c : cases) {
    const auto s = second_sonine(c.d, c.r, c.state);
    EXPECT_NEAR(s.a2, c.a2, 1e-6) << "d = " << c.d << " r = " << c.r;
    EXPECT_NEAR(s.a3, c.a3, 1e-6) << "d = " << c.d << " r = " << c.r;
  }
}

TEST(SecondSonine, ElasticLimitIsMaxwellian) {
  for (int d : {2, 3})
    for (auto state : {SonineState::homogeneous_cooling, SonineState::white_noise}) {
      const auto s = second_sonine(d, 1.0, state);
      EXPECT_EQ(s.a2, 0.0);
      EXPECT_EQ(s.a3, 0.0);
      const auto t = second_sonine(d, 0.999, state);
      EXPECT_LT(std::abs(t.a2), 1e-3);
    }
  EXPECT_THROW(second_sonine(4, 0.8, SonineState::white_noise), std::invalid_argument);
  EXPECT_THROW(second_sonine(3, 1.2, SonineState::white_noise), std::invalid_argument);
}

}  // namespace
}  // namespace haff::theory
