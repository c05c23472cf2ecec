// DSMC unit tests: the random stream, the kernels' impact laws, conservation, exact stops and
// sample points, split runs and checkpoints, the thermostat paths, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"
#include "md/observers/temperature.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md::dsmc {
namespace {

// One of the engine's thermostats that also records when it acts (global actions, per-particle
// kicks), for the tests of the DSMC's thermostat paths.
template <template <int> class Thermostat, int D>
struct Recording : Thermostat<D> {
  using Thermostat<D>::Thermostat;
  std::vector<double> global_times, kick_times;
  void begin_global(double t) {
    global_times.push_back(t);
    Thermostat<D>::begin_global(t);
  }
  void particle_kick(std::uint32_t i, std::uint32_t id, Vec<D>& v, double t) {
    kick_times.push_back(t);
    Thermostat<D>::particle_kick(i, id, v, t);
  }
};

WhiteNoiseParameters kicks(double A, double dt) {
  WhiteNoiseParameters p;
  p.A = A;
  p.dt = dt;
  return p;
}

template <int D>
std::vector<Vec<D>> maxwellian(std::size_t n, std::uint64_t seed = 7, double T0 = 1.0) {
  return draw_velocities<D>(n, VelocityDistribution::gaussian, T0, 1.0, seed, 0);
}

Parameters params(double r = 1.0, std::uint64_t seed = 11) {
  Parameters p;
  p.number_density = 0.05;
  p.chi = 1.05;
  p.restitution = r;
  p.maxwell_frequency = 0.7;
  p.seed = seed;
  return p;
}

template <int D>
double energy(const std::vector<Vec<D>>& v) {
  double e = 0.0;
  for (const auto& x : v) e += 0.5 * norm2<D>(x);
  return e;
}
template <int D>
Vec<D> momentum(const std::vector<Vec<D>>& v) {
  Vec<D> p{};
  for (const auto& x : v)
    for (int k = 0; k < D; ++k) p[k] += x[k];
  return p;
}

// --- random stream ----------------------------------------------------------------------------------

TEST(RandomStream, RestoredPositionContinuesTheStream) {
  RandomStream a(5, 3);
  std::vector<std::uint32_t> first;
  for (int k = 0; k < 333; ++k) first.push_back(a.next32());
  (void)a.normal();  // leaves a spare normal behind
  const auto pos = a.position();
  std::vector<std::uint32_t> rest;
  const double spare = a.normal();
  for (int k = 0; k < 1000; ++k) rest.push_back(a.next32());
  RandomStream b(5, 3);
  b.restore(pos);
  EXPECT_EQ(b.normal(), spare);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(b.next32(), rest[k]) << k;
  RandomStream c(5, 3);
  for (int k = 0; k < 333; ++k) ASSERT_EQ(c.next32(), first[k]);
  RandomStream other(5, 4);  // another realisation: another stream
  EXPECT_NE(other.next32(), RandomStream(5, 3).next32());
}

// Lemire's bounded integers are uniform: chi-square over 7 values from 7e5 draws. With 6 degrees
// of freedom the 1e-4 quantile is 27.86; the fixed seed makes the test deterministic.
TEST(RandomStream, BoundedIntegersAreUniform) {
  RandomStream s(1, 0);
  const std::uint32_t n = 7, thr = RandomStream::rejection_threshold(n);
  std::vector<double> count(n, 0.0);
  const int draws = 700000;
  for (int k = 0; k < draws; ++k) {
    const auto x = s.below(n, thr);
    ASSERT_LT(x, n);
    ++count[x];
  }
  double chi2 = 0.0;
  for (double c : count) chi2 += (c - draws / 7.0) * (c - draws / 7.0) / (draws / 7.0);
  EXPECT_LT(chi2, 27.86);
}

// --- impact laws --------------------------------------------------------------------------------------

// Hard spheres: n on the hemisphere g.n > 0 with density proportional to g.n, so <g^.n> = 2/3 in
// 3D (density 2c of c = cos on [0, 1]) and pi/4 in 2D (density cos/2 on (-pi/2, pi/2)). Maxwell
// model: n uniform, <(g^.n)^2> = 1/d. 2e5 samples: the standard error of the mean of a variable in
// [0, 1] is below 1.2e-3; the tolerance is 4 standard errors.
template <int D, class K>
void check_impacts(double expected_first_moment, double expected_second_moment) {
  RandomStream s(3, 0);
  Vec<D> g{};
  g[0] = 0.3;
  g[1] = -1.2;
  if constexpr (D == 3) g[2] = 0.7;
  const double g2 = norm2<D>(g), gabs = std::sqrt(g2);
  const int m = 200000;
  double s1 = 0, s1sq = 0, s2 = 0;
  for (int k = 0; k < m; ++k) {
    const Impact<D> imp = K::sample(g, g2, s);
    const double gn_abs = std::sqrt(imp.gn_abs2);
    ASSERT_GT(gn_abs, 0.0);
    // (g.n) n with |n| = 1: (g . gn_n) = (g.n)^2 = gn_abs2.
    ASSERT_NEAR(dot<D>(g, imp.gn_n), imp.gn_abs2, 1e-12 * g2);
    ASSERT_NEAR(norm2<D>(imp.gn_n), imp.gn_abs2, 1e-12 * g2);
    const double c = gn_abs / gabs;  // |g^.n|
    s1 += c;
    s1sq += c * c;
    s2 += c * c;
  }
  const double mean = s1 / m, se = std::sqrt((s1sq / m - mean * mean) / m);
  EXPECT_NEAR(mean, expected_first_moment, 4 * se) << K::name << " d = " << D;
  EXPECT_NEAR(s2 / m, expected_second_moment, 4e-3) << K::name << " d = " << D;
}

TEST(Kernels, HardSphereImpactDensityIsProportionalToNormalSpeed) {
  check_impacts<3, HardSphereKernel<3>>(2.0 / 3.0, 0.5);                     // <c^2> = int c^2 2c dc = 1/2
  check_impacts<2, HardSphereKernel<2>>(std::numbers::pi / 4.0, 2.0 / 3.0);  // <cos^2> = int cos^3/2 = 2/3
}
TEST(Kernels, MaxwellImpactDirectionIsIsotropic) {
  check_impacts<3, MaxwellKernel<3>>(0.5, 1.0 / 3.0);  // <|cos|> = 1/2 on the sphere
  check_impacts<2, MaxwellKernel<2>>(2.0 / std::numbers::pi, 0.5);
}

// --- conservation ----------------------------------------------------------------------------------

// Elastic collisions conserve energy and momentum in every collision; in floating point each
// collision adds a rounding error of order 2^-53 |v| to the energy and momentum sums, a random walk
// of about sqrt(C) 1e-16 after C collisions. 10^6 collisions: bounds 1e-11 (relative energy) and
// 1e-11 (momentum per particle, in units of sqrt(T/m)), a hundred times that walk.
template <int D, class K>
void check_conservation() {
  const std::size_t n = 1000;
  Simulation<D, K> sim(maxwellian<D>(n), params(1.0));
  const double e0 = energy<D>(sim.velocities());
  const Vec<D> p0 = momentum<D>(sim.velocities());
  sim.run(StopCondition::at_collisions(1000000));
  EXPECT_EQ(sim.counters().collisions, 1000000u);
  const double e1 = energy<D>(sim.velocities());
  const Vec<D> p1 = momentum<D>(sim.velocities());
  EXPECT_NEAR(e1 / e0, 1.0, 1e-11) << K::name << " d = " << D;
  for (int k = 0; k < D; ++k) {
    EXPECT_EQ(p0[k], 0.0);  // draw_velocities makes the total exactly zero
    EXPECT_NEAR(p1[k] / static_cast<double>(n), 0.0, 1e-11) << K::name << " d = " << D;
  }
  EXPECT_EQ(sim.counters().energy_loss, 0.0);
}

TEST(Simulation, ElasticCollisionsConserveEnergyAndMomentum) {
  check_conservation<3, HardSphereKernel<3>>();
  check_conservation<2, HardSphereKernel<2>>();
  check_conservation<3, MaxwellKernel<3>>();
  check_conservation<2, MaxwellKernel<2>>();
}

// Inelastic collisions: the energy lost is exactly the sum the counters report, and the momentum
// is still conserved.
TEST(Simulation, InelasticEnergyLossIsAccounted) {
  Simulation<3, HardSphereKernel<3>> sim(maxwellian<3>(2000), params(0.7));
  const double e0 = energy<3>(sim.velocities());
  sim.run(StopCondition::at_tau(20));
  const double e1 = energy<3>(sim.velocities());
  EXPECT_LT(e1, 0.5 * e0);
  EXPECT_NEAR((e0 - e1) / sim.counters().energy_loss, 1.0, 1e-10);
  for (double p : momentum<3>(sim.velocities())) EXPECT_NEAR(p, 0.0, 1e-11);
}

// --- clocks, stops and sample points ---------------------------------------------------------------

TEST(Simulation, StopsExactlyAtTheRequestedPoint) {
  const std::size_t n = 1001;
  Simulation<3, HardSphereKernel<3>> sim(maxwellian<3>(n), params(0.9));
  auto r = sim.run(StopCondition::at_tau(5.3));
  EXPECT_EQ(r.reason, StopReason::tau);
  EXPECT_EQ(sim.counters().collisions, static_cast<std::uint64_t>(std::ceil(5.3 * n / 2.0)));
  r = sim.run(StopCondition::at_time(sim.time() + 2.5));
  EXPECT_EQ(r.reason, StopReason::time);
  const double t = sim.time();
  r = sim.run(StopCondition::at_collisions(sim.counters().collisions + 777));
  EXPECT_EQ(r.reason, StopReason::collisions);
  EXPECT_GT(sim.time(), t);
  StopCondition events;
  events.events = sim.counters().events + 100;
  r = sim.run(events);
  EXPECT_EQ(r.reason, StopReason::events);
  EXPECT_EQ(sim.counters().events, events.events);
}

TEST(Simulation, TimeStopLandsOnTheExactTime) {
  Simulation<2, MaxwellKernel<2>> sim(maxwellian<2>(500), params(0.8));
  sim.run(StopCondition::at_time(12.5));
  EXPECT_EQ(sim.time(), 12.5);
  EXPECT_EQ(sim.view().time(), 12.5);
}

// Observers are sampled at the engine's points: in tau right after the collision that makes
// 2 C / N reach the request, in t at exactly t. The shared temperature observer runs unchanged.
TEST(Simulation, ObserversSampleAtTheirRequestedPoints) {
  const std::size_t n = 800;
  Simulation<3, HardSphereKernel<3>> sim(maxwellian<3>(n), params(0.9));
  TemperatureObserver<3> by_tau(SampleSchedule(Clock::tau, {0.0, 0.5, 1.25, 7.0}));
  TemperatureObserver<3> by_time(SampleSchedule(Clock::time, {0.0, 1.0, 2.0, 3.5}));
  sim.add_observer(by_tau);
  sim.add_observer(by_time);
  sim.run(StopCondition::at_tau(8));
  ASSERT_EQ(by_tau.samples().size(), 4u);
  const double req[] = {0.0, 0.5, 1.25, 7.0};
  double last_time = -1;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(by_tau.samples()[k].collisions, static_cast<std::uint64_t>(std::ceil(req[k] * n / 2.0)));
    EXPECT_GT(by_tau.samples()[k].time, last_time);
    last_time = by_tau.samples()[k].time;
  }
  ASSERT_EQ(by_time.samples().size(), 4u);
  const double treq[] = {0.0, 1.0, 2.0, 3.5};
  for (int k = 0; k < 4; ++k) EXPECT_EQ(by_time.samples()[k].time, treq[k]);
  // Cooling: every sample is colder than the one before.
  for (int k = 1; k < 4; ++k) EXPECT_LT(by_tau.samples()[k].temperature, by_tau.samples()[k - 1].temperature);
}

// A run stopped and continued (at a tau, at a time, at a sample point) follows the uninterrupted
// trajectory bit for bit: stops and samples never touch the state.
template <class Sim>
void check_split_runs(Sim a, Sim b, Sim c) {
  a.run(StopCondition::at_tau(12));
  b.run(StopCondition::at_tau(3.7));
  b.run(StopCondition::at_time(b.time() + 1.3));
  b.run(StopCondition::at_tau(12));
  TemperatureObserver<Sim::dimension> probe(SampleSchedule(Clock::time, {0.5, 1.5, 2.5}));
  c.add_observer(probe);
  c.run(StopCondition::at_tau(12));
  EXPECT_EQ(probe.samples().size(), 3u);
  c.clear_observers();
  md::testing::expect_identical(a.save_state(), b.save_state());
  md::testing::expect_identical(a.save_state(), c.save_state());
}
TEST(Simulation, SplitRunsFollowTheSameTrajectory) {
  using HS = Simulation<3, HardSphereKernel<3>>;
  const auto v = maxwellian<3>(600);
  check_split_runs(HS(v, params(0.8)), HS(v, params(0.8)), HS(v, params(0.8)));
  using MM = Simulation<2, MaxwellKernel<2>>;
  const auto w = maxwellian<2>(600);
  check_split_runs(MM(w, params(0.8)), MM(w, params(0.8)), MM(w, params(0.8)));
  // With a thermostat acting at its own times.
  using Heated = Simulation<3, HardSphereKernel<3>, WhiteNoise<3>>;
  const WhiteNoise<3> th(kicks(0.05, 0.2));
  Heated h1(v, params(0.8), th), h2(v, params(0.8), th), h3(v, params(0.8), th);
  h1.start_thermostat();
  h2.start_thermostat();
  h3.start_thermostat();
  check_split_runs(std::move(h1), std::move(h2), std::move(h3));
}

TEST(Simulation, CheckpointContinuesBitForBit) {
  using Sim = Simulation<3, HardSphereKernel<3>, WhiteNoisePoisson<3>>;
  const WhiteNoisePoisson<3> th(kicks(0.02, 0.5));
  Parameters p = params(0.85);
  p.track_positions = true;
  Sim a(maxwellian<3>(700), p, th);
  a.start_thermostat();
  a.run(StopCondition::at_tau(4));
  Sim b(a.save_state(), WhiteNoisePoisson<3>{});
  md::testing::expect_identical(a.save_state(), b.save_state());
  a.run(StopCondition::at_tau(11));
  b.run(StopCondition::at_tau(11));
  md::testing::expect_identical(a.save_state(), b.save_state());
  EXPECT_GT(a.counters().particle_kicks, 0u);
}

TEST(Simulation, ResetClockRestartsTimeTauAndCounters) {
  Simulation<3, MaxwellKernel<3>> sim(maxwellian<3>(400), params(1.0));
  sim.run(StopCondition::at_tau(5));
  sim.reset_clock();
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.tau(), 0.0);
  EXPECT_EQ(sim.counters().collisions, 0u);
  sim.run(StopCondition::at_tau(1));
  EXPECT_GT(sim.time(), 0.0);
  EXPECT_EQ(sim.counters().collisions, 200u);
}

// --- thermostat paths ----------------------------------------------------------------------------

// Global actions happen at t = k dt exactly, before samples and stops at the same instant, and the
// centre-of-mass removal keeps the momentum at zero to round-off.
TEST(Thermostat, GlobalKicksAtMultiplesOfDtWithZeroMomentum) {
  using Th = Recording<WhiteNoise, 3>;
  Simulation<3, HardSphereKernel<3>, Th> sim(maxwellian<3>(500), params(0.9), Th(kicks(0.01, 0.5)));
  sim.start_thermostat();
  sim.run(StopCondition::at_time(10.5));
  const auto& times = sim.thermostat().global_times;
  ASSERT_EQ(times.size(), 21u);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(times[k], 0.5 * static_cast<double>(k + 1));
  EXPECT_EQ(sim.counters().global_actions, 21u);
  for (double p : momentum<3>(sim.velocities())) EXPECT_NEAR(p, 0.0, 1e-12);
  // The majorant still bounds every speed and knows every fast particle.
  const auto& m = sim.majorant();
  std::size_t fast = 0;
  for (const auto& v : sim.velocities()) {
    EXPECT_LE(m.relative_speed2<3>(v), m.bound2());
    if (m.relative_speed2<3>(v) > m.split_speed2()) ++fast;
  }
  EXPECT_EQ(fast, m.fast_count());
}

// Per-particle events come in time order, each particle at its own Poisson times.
TEST(Thermostat, PoissonKicksInTimeOrder) {
  using Th = Recording<WhiteNoisePoisson, 2>;
  Simulation<2, HardSphereKernel<2>, Th> sim(maxwellian<2>(300), params(0.9), Th(kicks(0.01, 2.0)));
  sim.start_thermostat();
  sim.run(StopCondition::at_time(40.0));
  const auto& t = sim.thermostat().kick_times;
  ASSERT_FALSE(t.empty());
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  EXPECT_LE(t.back(), 40.0);
  // 300 particles x 40 / dt = 6000 kicks expected; Poisson standard deviation 77.
  EXPECT_NEAR(static_cast<double>(sim.counters().particle_kicks), 6000.0, 4 * 77.5);
  // The kicks are not compensated: the mean velocity wanders, and the bound, measured from the
  // mean velocity of the last refresh, still holds.
  const auto& m = sim.majorant();
  for (const auto& v : sim.velocities()) EXPECT_LE(m.relative_speed2<2>(v), m.bound2());
}

// A long cooling run: after 90 e-foldings of T the centre-of-mass velocity left by round-off
// (~1e-18 here) exceeds the thermal speed; the bound, taken from the mean velocity, keeps the
// acceptance at its Maxwellian value (0.36; 0.0035 with lab-frame speeds, see majorant.hpp).
TEST(Simulation, AcceptanceSurvivesLongCooling) {
  const std::size_t n = 2000;
  Simulation<3, HardSphereKernel<3>> sim(maxwellian<3>(n), params(0.8));
  sim.run(StopCondition::at_tau(750));
  const auto before = sim.scheme_stats().candidates;
  const auto collisions = sim.counters().collisions;
  sim.run(StopCondition::at_tau(800));
  const double acceptance = static_cast<double>(sim.counters().collisions - collisions) /
                            static_cast<double>(sim.scheme_stats().candidates - before);
  EXPECT_GT(acceptance, 0.3);
  EXPECT_LT(sim.view().temperature(), 1e-38);
}

// --- free-flight positions ------------------------------------------------------------------------

// With zero total momentum the centre of mass never moves: the unfolded positions sum to zero
// (to round-off), while each particle has moved.
TEST(Simulation, TrackedPositionsFollowFreeFlights) {
  Parameters p = params(0.9);
  p.track_positions = true;
  const std::size_t n = 500;
  Simulation<3, HardSphereKernel<3>> sim(maxwellian<3>(n), p);
  sim.run(StopCondition::at_tau(10));
  const View<3> v = sim.view();
  Vec<3> sum{};
  double msd = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<3> x = v.unwrapped_position(i);
    for (int k = 0; k < 3; ++k) sum[k] += x[k];
    msd += norm2<3>(x);
  }
  msd /= static_cast<double>(n);
  EXPECT_GT(msd, 1.0);
  for (double s : sum) EXPECT_NEAR(s / static_cast<double>(n), 0.0, 1e-9 * std::sqrt(msd));
}

// A gas at rest has no collisions: a run to a tau returns at once instead of waiting for ever, and
// a time stop is still reached.
TEST(Simulation, GasAtRestReportsNoMoreEvents) {
  std::vector<Vec<3>> v(100, Vec<3>{});
  Simulation<3, HardSphereKernel<3>> sim(v, params());
  EXPECT_EQ(sim.run(StopCondition::at_tau(1)).reason, StopReason::no_more_events);
  EXPECT_EQ(sim.run(StopCondition::at_time(5.0)).reason, StopReason::time);
  EXPECT_EQ(sim.time(), 5.0);
  EXPECT_EQ(sim.counters().collisions, 0u);
}

// --- bad input ------------------------------------------------------------------------------------

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The solver words its preconditions by the quantity, not by a configuration key (the configuration
// layer names the keys before a solver is built).
TEST(Simulation, BadInputNamesTheQuantity) {
  EXPECT_NE(error_of([] {
              Simulation<3, HardSphereKernel<3>>(maxwellian<3>(10), params(1.3));
            }).find("restitution coefficient r"),
            std::string::npos);
  EXPECT_NE(error_of([] { Simulation<3, HardSphereKernel<3>>(maxwellian<3>(1), params()); }).find("particle number N"),
            std::string::npos);
  Parameters p = params();
  p.maxwell_frequency = 0.0;
  EXPECT_NE(error_of([&] {
              Simulation<3, MaxwellKernel<3>>(maxwellian<3>(10), p);
            }).find("Maxwell-model collision frequency"),
            std::string::npos);
  p = params();
  p.chi = -1;
  EXPECT_NE(error_of([&] { Simulation<2, HardSphereKernel<2>>(maxwellian<2>(10), p); }).find("contact value chi"),
            std::string::npos);
}

}  // namespace
}  // namespace haff::md::dsmc
