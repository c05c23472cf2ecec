#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "md/config/load.hpp"
#include "tests/md/config/test_helpers.hpp"

namespace haff::md::config {
namespace {

using test::load;
using test::minimal_toml;

TEST(ConfigLoad, MinimalConfigTakesTheDocumentedDefaults) {
  const auto loaded = load(minimal_toml);
  const RunConfig& c = loaded.config;
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(c.system.d, 3);
  EXPECT_EQ(c.system.N, 100);
  ASSERT_TRUE(c.system.n.has_value());
  EXPECT_EQ(*c.system.n, 0.02);  // the paper's density when neither n nor box is given
  EXPECT_FALSE(c.system.box.has_value());
  EXPECT_EQ(c.system.sigma, 1.0);
  EXPECT_EQ(c.system.mass, 1.0);
  EXPECT_EQ(c.system.seed, 1);
  EXPECT_EQ(c.initial.T0, 1.0);
  EXPECT_EQ(c.initial.velocity, VelocityDistribution::gaussian);
  EXPECT_EQ(c.initial.placement, Placement::random);
  EXPECT_EQ(c.equilibration.tau, 100.0);
  EXPECT_EQ(c.production.rule, CollisionRule::named("constant"));
  EXPECT_EQ(c.production.r, 0.9);
  EXPECT_FALSE(c.production.t_c.has_value());
  EXPECT_EQ(c.production.tau_max, 10.0);
  EXPECT_FALSE(c.production.t_max.has_value());
  EXPECT_EQ(c.thermostat.kind, ThermostatKind::named("none"));
  EXPECT_FALSE(c.thermostat.dt.has_value());
  EXPECT_EQ(c.sampling.tau_w, std::vector<double>{0.0});
  EXPECT_EQ(c.sampling.clock, Clock::tau);
  EXPECT_EQ(c.sampling.tau.spacing, GridSpacing::log);
  EXPECT_EQ(c.sampling.tau.start, 0.1);
  EXPECT_EQ(c.sampling.tau.stop, 10.0);  // resolved from production.tau_max
  EXPECT_EQ(c.sampling.tau.points, 100);
  EXPECT_TRUE(c.sampling.tau.include_zero);
  EXPECT_EQ(c.sampling.t.spacing, GridSpacing::none);
  EXPECT_EQ(c.sampling.lag.stop, 10.0);  // tau_max minus the first waiting time 0
  EXPECT_TRUE(c.sampling.histogram.tau.empty());
  EXPECT_EQ(c.ensemble.realisations, 1);
  EXPECT_EQ(c.ensemble.first, 0);
  EXPECT_EQ(c.ensemble.threads, 1);
  EXPECT_EQ(c.output.path, "haff.h5");
  EXPECT_TRUE(c.output.per_realisation);
  EXPECT_EQ(c.checkpoint.interval, 1800.0);
  EXPECT_EQ(c.checkpoint.path, "haff.h5.checkpoint");
}

TEST(ConfigLoad, ReadsEveryKindOfValue) {
  const auto c = load(R"(
[system]
d = 2
N = 400
box = [30, 40.5]
sigma = 1.5
mass = 2
seed = 77
[initial]
T0 = 0.5
velocity = "uniform"
placement = "lattice"
[equilibration]
tau = 0
[production]
rule = "tc"
r = 0.5
t_c = 1e-4
t_max = 20.0
collisions_max = 2.5e6
[thermostat]
kind = "white_noise_poisson"
A = 0.002
dt = 0.25
noise = "gaussian"
[sampling]
observables = ["temperature", "pressure"]
two_time = ["velocity_autocorrelation", "mean_square_displacement"]
tau_w = [1.0, 2.0]
clock = "t"
t = { spacing = "linear", start = 0.0, points = 5 }
[sampling.tau]
spacing = "list"
values = [0.5, 1.5]
[sampling.lag]
spacing = "linear"
start = 0.0
stop = 4.0
points = 3
[sampling.histogram]
tau = [0.0]
bins = 20
range = 4.0
scaled = false
kinds = ["speed"]
[ensemble]
realisations = 8
first = 16
threads = 0
[output]
path = "x.h5"
per_realisation = false
author = "A. N. Author"
[checkpoint]
interval = 0
path = "x.ckpt"
)")
                     .config;
  EXPECT_EQ(c.system.d, 2);
  EXPECT_EQ(c.system.box, (std::vector<double>{30.0, 40.5}));
  EXPECT_FALSE(c.system.n.has_value());
  EXPECT_DOUBLE_EQ(c.system.number_density(), 400.0 / (30.0 * 40.5));
  EXPECT_EQ(c.system.mass, 2.0);
  EXPECT_EQ(c.system.seed, 77);
  EXPECT_EQ(c.initial.velocity, VelocityDistribution::uniform);
  EXPECT_EQ(c.initial.placement, Placement::lattice);
  EXPECT_EQ(c.equilibration.tau, 0.0);
  EXPECT_EQ(c.production.rule, CollisionRule::named("tc"));
  EXPECT_EQ(c.production.t_c, 1e-4);
  EXPECT_FALSE(c.production.tau_max.has_value());
  EXPECT_EQ(c.production.collisions_max, 2500000);  // an integral float is accepted for an integer
  EXPECT_EQ(c.thermostat.kind, ThermostatKind::named("white_noise_poisson"));
  EXPECT_EQ(c.thermostat.noise, NoiseDistribution::gaussian);
  EXPECT_EQ(c.thermostat.dt, 0.25);
  EXPECT_EQ(c.sampling.observables, (std::vector<std::string>{"temperature", "pressure"}));
  EXPECT_EQ(c.sampling.clock, Clock::time);
  EXPECT_EQ(c.sampling.t.stop, 20.0);  // resolved from production.t_max
  EXPECT_EQ(c.sampling.t.expand(), (std::vector<double>{0.0, 5.0, 10.0, 15.0, 20.0}));
  EXPECT_EQ(c.sampling.tau.expand(), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(c.sampling.lag.expand(), (std::vector<double>{0.0, 2.0, 4.0}));
  EXPECT_EQ(c.sampling.histogram.kinds, std::vector<std::string>{"speed"});
  EXPECT_FALSE(c.sampling.histogram.scaled);
  EXPECT_EQ(c.ensemble.first, 16);
  EXPECT_EQ(c.ensemble.threads, 0);
  EXPECT_FALSE(c.output.per_realisation);
  EXPECT_EQ(c.output.author, "A. N. Author");
  EXPECT_EQ(c.checkpoint.interval, 0.0);
  EXPECT_EQ(c.checkpoint.path, "x.ckpt");
}

TEST(ConfigOverrides, SetReplacesAndAddsKeysBeforeValidation) {
  // The file's r is out of range; the override fixes it before anything is checked.
  const auto c =
      load(std::string(R"(
[system]
N = 100
[production]
r = 1.3
tau_max = 10.0
)"),
           {"production.r=0.75", "thermostat.kind=white_noise", "thermostat.dt=0.5", "system.box=[20, 20, 20]",
            "sampling.tau={spacing=\"list\", values=[1, 2]}", "output.path=out/run 1.h5", "output.author=1984",
            "checkpoint.interval=0", "  ensemble.realisations = 3 "})
          .config;
  EXPECT_EQ(c.production.r, 0.75);
  EXPECT_EQ(c.thermostat.kind, ThermostatKind::named("white_noise"));  // a bare word is a string
  EXPECT_EQ(c.thermostat.dt, 0.5);
  EXPECT_EQ(c.system.box, (std::vector<double>{20.0, 20.0, 20.0}));
  EXPECT_FALSE(c.system.n.has_value());  // no default density once the box is given
  EXPECT_EQ(c.sampling.tau.spacing, GridSpacing::list);
  EXPECT_EQ(c.sampling.tau.values, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(c.output.path, "out/run 1.h5");
  EXPECT_EQ(c.output.author, "1984");  // string keys take the text as it stands
  EXPECT_EQ(c.checkpoint.interval, 0.0);
  EXPECT_EQ(c.checkpoint.path, "out/run 1.h5.checkpoint");  // derived from the overridden output path
  EXPECT_EQ(c.ensemble.realisations, 3);
  // A quoted value is TOML: the quotes are not part of the string.
  EXPECT_EQ(load(minimal_toml, {"output.author=\"Q\""}).config.output.author, "Q");
}

TEST(ConfigOverrides, LaterSetWins) {
  EXPECT_EQ(load(minimal_toml, {"production.r=0.5", "production.r=0.6"}).config.production.r, 0.6);
}

TEST(ConfigLoad, KeysWithoutEffectWarnAndAreDropped) {
  const auto loaded = load(std::string(minimal_toml) + R"(
[thermostat]
A = 0.5
noise = "gaussian"
)");
  ASSERT_EQ(loaded.warnings.size(), 2u);
  EXPECT_NE(loaded.warnings[0].find("thermostat.A is ignored: it only has an effect when `thermostat.kind` is not "
                                    "\"none\""),
            std::string::npos)
      << loaded.warnings[0];
  // Canonical form: an ignored key goes back to its default, so equal runs compare equal.
  EXPECT_EQ(loaded.config, load(minimal_toml).config);
}

TEST(ConfigLoad, TcDurationIsIgnoredUnderConstantRule) {
  const auto loaded = load(minimal_toml, {"production.t_c=0.01"});
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("production.t_c is ignored"), std::string::npos);
  EXPECT_FALSE(loaded.config.production.t_c.has_value());
}

TEST(ConfigLoad, DerivedQuantities) {
  const auto c = load(minimal_toml, {"system.n=0.1"}).config;
  const auto edges = c.system.box_edges();
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_NEAR(edges[0], std::cbrt(1000.0), 1e-12);
  EXPECT_NEAR(c.system.volume(), 1000.0, 1e-9);
  EXPECT_NEAR(c.system.packing_fraction(), 0.1 * std::numbers::pi / 6.0, 1e-15);
  const auto d2 = load(minimal_toml, {"system.d=2", "system.n=0.25"}).config;
  EXPECT_NEAR(d2.system.box_edges()[1], 20.0, 1e-12);
  EXPECT_NEAR(d2.system.packing_fraction(), 0.25 * std::numbers::pi / 4.0, 1e-15);
}

// Without thermostat.dt a heated run kicks every 0.1 mean free times at the closed-form steady
// temperature (md/thermostats/defaults.hpp, paper/dt_study.md), written out here independently:
// Ts = [d H / (eps omega_1 (1 + 3 a2/16))]^(2/3), H = (A/12)(1 - 1/N), omega_1 = 4 sqrt(pi) chi n,
// a2 of van Noije & Ernst's white-noise state, mean free time 1/(omega_1 sqrt(Ts) (1 - a2/16)).
TEST(ConfigLoad, KickIntervalDefaultsToATenthOfTheSteadyMeanFreeTime) {
  const auto c = load(minimal_toml, {"thermostat.kind=white_noise"}).config;
  ASSERT_TRUE(c.thermostat.dt.has_value());
  const double r = 0.9, n = 0.02, N = 100.0, A = 0.001, d = 3.0;
  const double phi = std::numbers::pi * n / 6.0;
  const double chi = (1.0 - phi / 2.0) / std::pow(1.0 - phi, 3);
  const double omega1 = 4.0 * std::sqrt(std::numbers::pi) * chi * n;
  const double a2 = 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) /
                    (73.0 + 56.0 * d - 3.0 * r * (35.0 + 8.0 * d) + 30.0 * r * r * (1.0 - r));
  const double H = A / 12.0 * (1.0 - 1.0 / N);
  const double Ts = std::pow(d * H / ((1.0 - r * r) * omega1 * (1.0 + 3.0 * a2 / 16.0)), 2.0 / 3.0);
  EXPECT_NEAR(*c.thermostat.dt, 0.1 / (omega1 * std::sqrt(Ts) * (1.0 - a2 / 16.0)), 1e-12);
  // An explicit dt is kept.
  EXPECT_EQ(*load(minimal_toml, {"thermostat.kind=white_noise", "thermostat.dt=0.5"}).config.thermostat.dt, 0.5);
}

TEST(ConfigLoad, LatticePlacementAllowsDenseSystems) {
  // phi = 0.8 pi/6 = 0.419: beyond random sequential placement, fine on a lattice.
  EXPECT_NO_THROW(load(minimal_toml, {"system.n=0.8", "initial.placement=lattice"}));
}

TEST(ConfigLoad, LagGridFollowsTheFirstWaitingTimeInEitherClock) {
  const auto tau = load(minimal_toml, {"sampling.tau_w=[2.0, 4.0]"}).config;
  EXPECT_EQ(tau.sampling.lag.stop, 8.0);
  const auto t = load(minimal_toml, {"production.t_max=50", "sampling.clock=t", "sampling.tau_w=[5.0]"}).config;
  EXPECT_EQ(t.sampling.lag.stop, 45.0);
  // No waiting times: the lag grid has no effect and is left at its defaults.
  const auto none = load(minimal_toml, {"sampling.tau_w=[]"}).config;
  EXPECT_FALSE(none.sampling.lag.stop.has_value());
}

}  // namespace
}  // namespace haff::md::config
