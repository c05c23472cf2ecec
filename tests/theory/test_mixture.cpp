// The mixture theory (theory/mixture.hpp) in its limits: one species and identical species give
// the single-species theory (cooling rate, a2, steady temperature) to round-off; the elastic
// mixture is at equipartition exactly; the tracer limit equals its closed-form cubic; relabelling
// the species and splitting one into two identical ones change nothing; the heated state obeys
// its balances and scales with A; bad input is rejected by name.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "theory/collision_frequency.hpp"
#include "theory/cooling.hpp"
#include "theory/heating.hpp"
#include "theory/mixture.hpp"
#include "theory/sonine.hpp"
#include "theory/steady_state.hpp"

namespace haff::theory {
namespace {

constexpr auto maxwellian = SonineApproximation::maxwellian;
constexpr auto sonine = SonineApproximation::linear;

Mixture one_species(int d, double n, double mass, double sigma, double r) {
  return Mixture{d, n, {{mass, sigma, 1.0}}, {r}};
}

// Species 2 of the binary mixtures below is the same gas as species 1 under another name.
Mixture identical_pair(int d, double n, double mass, double sigma, double r, double x1) {
  return Mixture{d, n, {{mass, sigma, x1}, {mass, sigma, 1.0 - x1}}, {r, r, r, r}};
}

double ratio(const std::vector<double>& T) {
  return T[0] / T[1];
}

TEST(Mixture, OneSpeciesCoolingRateIsTheSingleSpeciesOne) {
  for (int d : {2, 3})
    for (double r : {0.6, 0.85, 1.0}) {
      const Gas gas{d, 0.1, 1.3, 2.0};
      for (const Mixture& m : {one_species(d, 0.1, 2.0, 1.3, r), identical_pair(d, 0.1, 2.0, 1.3, r, 0.3)}) {
        const std::vector<double> T(m.size(), 0.7), a(m.size(), -0.02);
        const double zeta_m = cooling_rate(gas, r, 0.7, 0.0, maxwellian);
        const double zeta_s = cooling_rate(gas, r, 0.7, -0.02, sonine);
        for (double z : partial_cooling_rates(m, T)) EXPECT_NEAR(z, zeta_m, 1e-14 + 1e-13 * zeta_m) << d << " " << r;
        for (double z : partial_cooling_rates(m, T, a)) EXPECT_NEAR(z, zeta_s, 1e-14 + 1e-13 * zeta_s) << d;
        const double omega = collision_frequency(gas, 0.7, -0.02, sonine);
        for (double w : collision_frequencies(m, T, a)) EXPECT_NEAR(w, omega, 1e-13 * omega) << d;
      }
    }
}

TEST(Mixture, OneSpeciesCoolingStateIsHaffsLawWithVanNoijeErnst) {
  for (int d : {2, 3})
    for (double r : {0.5, 0.8, 0.95})
      for (const Mixture& m : {one_species(d, 0.02, 1.0, 1.0, r), identical_pair(d, 0.02, 1.0, 1.0, r, 0.5),
                               identical_pair(d, 0.02, 1.0, 1.0, r, 0.9)}) {
        const auto hcs = mixture_cooling_state(m, maxwellian);
        for (double g : hcs.temperature_fractions) EXPECT_EQ(g, 1.0);
        EXPECT_NEAR(hcs.cooling_rate_tau, (1 - r * r) / d, 1e-14) << d << " " << r;
        const auto s = mixture_cooling_state(m, sonine);
        const double a2 = a2_linear(d, r, SonineState::homogeneous_cooling);
        for (double a : s.a2) EXPECT_NEAR(a, a2, 1e-14) << d << " " << r;
        for (double g : s.temperature_fractions) EXPECT_NEAR(g, 1.0, 1e-14);
        EXPECT_NEAR(s.cooling_rate_tau, (1 - r * r) / d * (1 + 3 * a2 / 16) / (1 - a2 / 16), 1e-14) << d << " " << r;
        const Gas gas{d, 0.02, 1.0, 1.0};
        EXPECT_NEAR(s.collision_rate_t, collision_frequency(gas, 1.0, a2, sonine), 1e-15);
        EXPECT_NEAR(s.cooling_rate_t, cooling_rate(gas, r, 1.0, a2, sonine), 1e-15);
      }
}

TEST(Mixture, OneSpeciesSteadyStateIsTheSingleSpeciesOne) {
  for (int d : {2, 3})
    for (double r : {0.7, 0.9})
      for (long long N : {0LL, 50LL, 500000LL})
        for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity}) {
          const double mass = 1.7;
          const Gas gas{d, 0.02, 1.0, mass};
          const SteadyState single = steady_state(gas, r, WhiteNoiseHeating{0.001, 1.0 / 12.0, N});
          const MixtureHeating h{0.001, 1.0 / 12.0, N, scaling};
          for (const Mixture& m : {one_species(d, 0.02, mass, 1.0, r), identical_pair(d, 0.02, mass, 1.0, r, 0.4)}) {
            for (double H : species_heating_rates(m, h)) EXPECT_NEAR(H, single.heating_rate, 1e-16);
            const auto mx = mixture_steady_state(m, h, maxwellian);
            const auto so = mixture_steady_state(m, h, sonine);
            for (double T : mx.temperatures) EXPECT_NEAR(T, single.Ts_maxwellian, 1e-13 * T) << d << " " << N;
            for (double T : so.temperatures) EXPECT_NEAR(T, single.Ts, 1e-13 * T) << d << " " << N;
            for (double a : so.a2) EXPECT_NEAR(a, single.a2, 1e-14);
            EXPECT_NEAR(so.collision_rate, single.omega_Ts, 1e-12 * single.omega_Ts);
          }
        }
}

// A species present alone (x_1 = 1) is the single-species gas whatever the other one is; the
// other one is its tracer.
TEST(Mixture, PureSpeciesIgnoresTheAbsentOne) {
  const Mixture m = binary_mixture({3, 0.05, 3.0, 1.5, 1.0, 0.8, 0.6, 0.7});
  const Gas gas{3, 0.05, 1.5, 3.0};
  const auto hcs = mixture_cooling_state(m, sonine);
  const double a2 = a2_linear(3, 0.8, SonineState::homogeneous_cooling);
  EXPECT_NEAR(hcs.a2[0], a2, 1e-14);
  EXPECT_NEAR(hcs.temperature_fractions[0], 1.0, 1e-15);
  EXPECT_NEAR(hcs.cooling_rate_tau, 0.36 / 3 * (1 + 3 * a2 / 16) / (1 - a2 / 16), 1e-14);
  const MixtureHeating h{0.002, 1.0 / 12.0, 1000, NoiseScaling::velocity};
  const auto steady = mixture_steady_state(m, h, maxwellian);
  const SteadyState single = steady_state(gas, 0.8, WhiteNoiseHeating{0.002, 1.0 / 12.0, 1000}, maxwellian);
  EXPECT_NEAR(steady.temperatures[0], single.Ts_maxwellian, 1e-13);
  EXPECT_NEAR(steady.temperature, single.Ts_maxwellian, 1e-13);
}

// Elastic collisions conserve energy and the equilibrium is equipartition: every ratio is 1
// (exactly at the Maxwellian level, where the exchange term vanishes identically), the a_i vanish,
// nothing cools, and a heated elastic mixture has no steady state.
TEST(Mixture, ElasticMixtureIsAtEquipartition) {
  for (int d : {2, 3})
    for (double mu : {0.1, 2.0, 4.0, 30.0})
      for (double w : {0.5, 1.0, 2.0})
        for (double x1 : {0.0, 0.2, 0.5}) {
          const Mixture m = binary_mixture({d, 0.05, mu, w, x1, 1.0, 1.0, 1.0});
          const auto hcs = mixture_cooling_state(m, maxwellian);
          EXPECT_EQ(ratio(hcs.temperature_fractions), 1.0) << d << " " << mu << " " << w << " " << x1;
          EXPECT_EQ(hcs.cooling_rate_t, 0.0);
          const auto s = mixture_cooling_state(m, sonine);
          EXPECT_NEAR(ratio(s.temperature_fractions), 1.0, 1e-14);
          for (double a : s.a2) EXPECT_NEAR(a, 0.0, 1e-14);
          for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity}) {
            const MixtureHeating h{0.001, 1.0 / 12.0, 1000, scaling};
            EXPECT_EQ(ratio(mixture_heated_ratios(m, h, maxwellian)), 1.0);
            EXPECT_NEAR(ratio(mixture_heated_ratios(m, h, sonine)), 1.0, 1e-14);
            EXPECT_THROW(mixture_steady_state(m, h), std::invalid_argument);
          }
        }
}

// Close to elastic the ratios approach 1 continuously (corrections of order 1 - r, here 10^-3,
// times a factor of order the mass ratio).
TEST(Mixture, NearlyElasticIsNearEquipartition) {
  const Mixture m = binary_mixture({3, 0.02, 4.0, 2.0, 0.5, 0.999, 0.999, 0.999});
  const double hcs = ratio(mixture_cooling_state(m).temperature_fractions);
  EXPECT_GT(hcs, 1.0);
  EXPECT_LT(hcs - 1.0, 5e-3);
  const double force = ratio(mixture_heated_ratios(m, {1.0, 1.0 / 12.0, 0, NoiseScaling::force}));
  const double velocity = ratio(mixture_heated_ratios(m, {1.0, 1.0 / 12.0, 0, NoiseScaling::velocity}));
  EXPECT_LT(std::abs(force - 1.0), 5e-3);
  EXPECT_LT(std::abs(velocity - 1.0), 5e-3);
  EXPECT_LT(force, velocity);
}

// x_1 = 0: the general solver (every pair, Brent on the ratio) against the closed-form cubic of
// the tracer; x_1 small: the same to first order in x_1 (a heavy tracer is hot, T_1/T_2 up to
// 3000 here, and its feedback on the host, of order x_1 T_1/T_2, is amplified in the ratio:
// x_1 = 1e-10 keeps it below 1e-5).
TEST(Mixture, TracerLimitIsTheCubic) {
  for (int d : {2, 3})
    for (double mu : {0.05, 0.5, 2.0, 4.0, 50.0})
      for (double w : {0.5, 1.0, 3.0})
        for (double r12 : {0.6, 0.9}) {
          const BinaryMixtureInputs in{d, 0.05, mu, w, 0.0, 0.3, 0.8, r12};
          const Mixture m = binary_mixture(in);
          const double hcs = ratio(mixture_cooling_state(m).temperature_fractions);
          EXPECT_NEAR(hcs, tracer_temperature_ratio_hcs(m, 0), 1e-12 * hcs) << d << " " << mu << " " << w;
          for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity})
            for (long long N : {0LL, 100LL}) {
              const MixtureHeating h{0.001, 1.0 / 12.0, N, scaling};
              const double heated = ratio(mixture_heated_ratios(m, h));
              EXPECT_NEAR(heated, tracer_temperature_ratio_heated(m, 0, h), 1e-12 * heated) << d << " " << mu;
            }
          BinaryMixtureInputs dilute = in;
          dilute.x1 = 1e-10;
          EXPECT_NEAR(ratio(mixture_cooling_state(binary_mixture(dilute)).temperature_fractions), hcs, 1e-5 * hcs);
        }
}

// A tracer mechanically identical to the host (same mass, size, restitution) has its temperature.
TEST(Mixture, IdenticalTracerHasTheHostTemperature) {
  for (int d : {2, 3}) {
    const Mixture m = binary_mixture({d, 0.05, 1.0, 1.0, 0.0, 0.5, 0.7, 0.7});
    EXPECT_NEAR(tracer_temperature_ratio_hcs(m, 0), 1.0, 1e-14);
    EXPECT_NEAR(ratio(mixture_cooling_state(m).temperature_fractions), 1.0, 1e-14);
  }
}

// Relabelling: swapping the two species (their masses, sizes, fractions and restitutions) inverts
// the ratios and swaps the a_i; the mixture's cooling rate is unchanged. With x_1 = 1/2, equal
// sizes and r_11 = r_22 this is the mass ratio swapped: T_1/T_2 at 1/mu is 1/(T_1/T_2 at mu).
TEST(Mixture, RelabellingTheSpeciesInvertsTheRatio) {
  for (int d : {2, 3})
    for (const auto approximation : {maxwellian, sonine}) {
      const Mixture a = binary_mixture({d, 0.1, 3.0, 1.7, 0.3, 0.7, 0.9, 0.8});
      const Mixture b = binary_mixture({d, 0.1, 1.0 / 3.0, 1.0 / 1.7, 0.7, 0.9, 0.7, 0.8, 3.0, 1.7});
      const auto ha = mixture_cooling_state(a, approximation), hb = mixture_cooling_state(b, approximation);
      EXPECT_NEAR(ratio(ha.temperature_fractions) * ratio(hb.temperature_fractions), 1.0, 1e-13);
      EXPECT_NEAR(ha.a2[0], hb.a2[1], 1e-14);
      EXPECT_NEAR(ha.a2[1], hb.a2[0], 1e-14);
      EXPECT_NEAR(ha.cooling_rate_tau, hb.cooling_rate_tau, 1e-14);
      for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity}) {
        const MixtureHeating h{0.003, 1.0 / 12.0, 200, scaling};
        const auto sa = mixture_steady_state(a, h, approximation), sb = mixture_steady_state(b, h, approximation);
        EXPECT_NEAR(sa.temperatures[0], sb.temperatures[1], 1e-13 * sa.temperatures[0]);
        EXPECT_NEAR(sa.temperatures[1], sb.temperatures[0], 1e-13 * sa.temperatures[1]);
      }
      // The mass ratio swapped (the units of species 2 do not change a ratio).
      const double up =
          ratio(mixture_cooling_state(binary_mixture({d, 0.02, 4.0, 1.0, 0.5, 0.8, 0.8, 0.8}), approximation)
                    .temperature_fractions);
      const double down =
          ratio(mixture_cooling_state(binary_mixture({d, 0.02, 0.25, 1.0, 0.5, 0.8, 0.8, 0.8}), approximation)
                    .temperature_fractions);
      EXPECT_GT(up, 1.05);  // the heavy species is the hotter one
      EXPECT_NEAR(up * down, 1.0, 1e-13);
    }
}

// Three species, two of them identical: the same as the binary mixture with their fractions
// added (exercises the multi-species solver, GSL's hybrid method).
TEST(Mixture, SplittingASpeciesChangesNothing) {
  for (int d : {2, 3})
    for (const auto approximation : {maxwellian, sonine}) {
      const Mixture two{d, 0.05, {{4.0, 2.0, 0.3}, {1.0, 1.0, 0.7}}, {0.8, 0.85, 0.85, 0.9}};
      const Mixture three{d,
                          0.05,
                          {{1.0, 1.0, 0.2}, {4.0, 2.0, 0.3}, {1.0, 1.0, 0.5}},
                          {0.9, 0.85, 0.9, 0.85, 0.8, 0.85, 0.9, 0.85, 0.9}};
      const auto h2 = mixture_cooling_state(two, approximation), h3 = mixture_cooling_state(three, approximation);
      EXPECT_NEAR(h3.temperature_fractions[1], h2.temperature_fractions[0], 1e-12);
      EXPECT_NEAR(h3.temperature_fractions[0], h2.temperature_fractions[1], 1e-12);
      EXPECT_NEAR(h3.temperature_fractions[2], h2.temperature_fractions[1], 1e-12);
      EXPECT_NEAR(h3.a2[1], h2.a2[0], 1e-12);
      EXPECT_NEAR(h3.a2[2], h2.a2[1], 1e-12);
      EXPECT_NEAR(h3.cooling_rate_tau, h2.cooling_rate_tau, 1e-13);
      const MixtureHeating h{0.001, 1.0 / 12.0, 0, NoiseScaling::force};
      const auto s2 = mixture_steady_state(two, h, approximation), s3 = mixture_steady_state(three, h, approximation);
      EXPECT_NEAR(s3.temperatures[1], s2.temperatures[0], 1e-12 * s2.temperatures[0]);
      EXPECT_NEAR(s3.temperatures[2], s2.temperatures[1], 1e-12 * s2.temperatures[1]);
    }
}

// The HCS: every zeta_i equals the mixture's; the steady state: zeta_i T_i = H_i, T ~ A^(2/3),
// the ratios independent of A.
TEST(Mixture, StatesSatisfyTheirBalances) {
  for (int d : {2, 3})
    for (const auto approximation : {maxwellian, sonine}) {
      const Mixture m{d, 0.1, {{2.0, 1.5, 0.4}, {1.0, 1.0, 0.6}}, {0.7, 0.8, 0.8, 0.95}};
      const auto hcs = mixture_cooling_state(m, approximation);
      const auto& g = hcs.temperature_fractions;
      EXPECT_NEAR(m.species[0].fraction * g[0] + m.species[1].fraction * g[1], 1.0, 1e-15);
      const auto zeta = partial_cooling_rates(m, g, hcs.a2);
      for (double z : zeta) EXPECT_NEAR(z, hcs.cooling_rate_t, 1e-13 * hcs.cooling_rate_t);
      // At the Sonine level the a_i are the stationary ones of these temperatures.
      if (approximation == sonine) {
        const auto a = sonine_coefficients(m, g, SonineState::homogeneous_cooling);
        EXPECT_NEAR(a[0], hcs.a2[0], 1e-15);
      }
      for (const auto scaling : {NoiseScaling::force, NoiseScaling::velocity}) {
        const MixtureHeating h{0.001, 1.0 / 12.0, 300, scaling, 1.3};
        const auto st = mixture_steady_state(m, h, approximation);
        const auto z = partial_cooling_rates(m, st.temperatures, st.a2);
        for (int i = 0; i < 2; ++i)
          EXPECT_NEAR(z[i] * st.temperatures[i], st.heating_rates[i], 1e-12 * st.heating_rates[i]) << d << " " << i;
        MixtureHeating h8 = h;
        h8.amplitude = 0.008;
        const auto st8 = mixture_steady_state(m, h8, approximation);
        for (int i = 0; i < 2; ++i) EXPECT_NEAR(st8.temperatures[i], 4.0 * st.temperatures[i], 1e-12);
      }
    }
}

// The two noise conventions bracket each other as their energy inputs say: the velocity kick
// heats the heavy species more (input ~ m_i), the force kick the light one (input ~ 1/m_i).
TEST(Mixture, NoiseConventionsOrderTheRatios) {
  const Mixture m = binary_mixture({3, 0.02, 4.0, 1.0, 0.5, 0.8, 0.8, 0.8});
  const double force = ratio(mixture_heated_ratios(m, {1.0, 1.0 / 12.0, 0, NoiseScaling::force}));
  const double velocity = ratio(mixture_heated_ratios(m, {1.0, 1.0 / 12.0, 0, NoiseScaling::velocity}));
  const double hcs = ratio(mixture_cooling_state(m).temperature_fractions);
  EXPECT_LT(force, 1.0);
  EXPECT_GT(velocity, hcs);
  EXPECT_GT(hcs, 1.0);
  // The force convention's reference mass scales every H_i alike: the ratio does not depend on it.
  const double force_ref = ratio(mixture_heated_ratios(m, {1.0, 1.0 / 12.0, 0, NoiseScaling::force, 7.0}));
  EXPECT_NEAR(force_ref, force, 1e-14);
}

// Every collision is counted once by each partner: n_i omega_ij = n_j omega_ji; the row sums are
// the collision frequencies and sum_i x_i omega_i is the collision clock.
TEST(Mixture, PairCollisionFrequenciesBalance) {
  for (int d : {2, 3}) {
    const Mixture m{d, 0.1, {{3.0, 2.0, 0.25}, {1.0, 1.0, 0.75}}, {0.8, 0.9, 0.9, 0.7}};
    const std::vector<double> T{2.0, 0.5}, a{0.02, -0.04};
    for (const auto& aa : {std::vector<double>{}, a}) {
      const auto w = pair_collision_frequencies(m, T, aa);
      EXPECT_NEAR(0.25 * w[1], 0.75 * w[2], 1e-15) << d;
      const auto omega = collision_frequencies(m, T, aa);
      EXPECT_EQ(omega[0], w[0] + w[1]);
      EXPECT_NEAR(collision_rate(m, T, aa), 0.25 * omega[0] + 0.75 * omega[1], 1e-15);
    }
  }
}

TEST(Mixture, RejectsBadInputByName) {
  auto expect_message = [](const Mixture& m, const char* text) {
    try {
      validate(m);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_message(Mixture{4, 0.02, {{1, 1, 1}}, {0.9}}, "d = 4");
  expect_message(Mixture{3, 0.02, {}, {}}, "at least one species");
  expect_message(Mixture{3, 0.02, {{-1, 1, 1}}, {0.9}}, "mass m_1");
  expect_message(Mixture{3, 0.02, {{1, 1, 0.5}, {1, 0, 0.5}}, {0.9, 0.9, 0.9, 0.9}}, "diameter sigma_2");
  expect_message(Mixture{3, 0.02, {{1, 1, 0.5}, {1, 1, 0.6}}, {0.9, 0.9, 0.9, 0.9}}, "sum to 1.1");
  expect_message(Mixture{3, 0.02, {{1, 1, 1.5}, {1, 1, -0.5}}, {0.9, 0.9, 0.9, 0.9}}, "mole fraction x_2");
  expect_message(Mixture{3, 0.02, {{1, 1, 0.5}, {1, 1, 0.5}}, {0.9, 0.9, 0.9}}, "has 3 entries");
  expect_message(Mixture{3, 0.02, {{1, 1, 0.5}, {1, 1, 0.5}}, {0.9, 0.8, 0.7, 0.9}}, "not symmetric");
  expect_message(Mixture{3, 0.02, {{1, 1, 0.5}, {1, 1, 0.5}}, {0.9, 1.2, 1.2, 0.9}}, "r_12 = 1.2");
  expect_message(Mixture{3, 1.5, {{1, 1, 0.5}, {1, 1.2, 0.5}}, {0.9, 0.9, 0.9, 0.9}}, "close packing");
  EXPECT_THROW(binary_mixture({3, 0.02, 0.0, 1.0, 0.5, 0.9, 0.9, 0.9}), std::invalid_argument);
  EXPECT_THROW(binary_mixture({3, 0.02, 1.0, 1.0, 1.5, 0.9, 0.9, 0.9}), std::invalid_argument);
  const Mixture ok = binary_mixture({3, 0.02, 2.0, 1.0, 0.5, 0.9, 0.9, 0.9});
  EXPECT_THROW(mixture_cooling_state(ok, SonineApproximation::nonlinear), std::invalid_argument);
  EXPECT_THROW(species_heating_rates(ok, {0.001, 1.0 / 12.0, 1, NoiseScaling::force}), std::invalid_argument);
  EXPECT_THROW(mixture_steady_state(ok, {0.0, 1.0 / 12.0, 0, NoiseScaling::force}), std::invalid_argument);
  EXPECT_THROW(tracer_temperature_ratio_hcs(ok, 0), std::invalid_argument);  // x_1 = 0.5: no tracer
}

}  // namespace
}  // namespace haff::theory
