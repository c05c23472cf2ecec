// Uniform shear flow in DSMC (md/dsmc/shear_streaming.hpp): the sheared homogeneous Boltzmann-Enskog
// equation through the run driver (system.boundary = "lees-edwards"), its steady state against
// kinetic theory (theory/shear.hpp), the exact energy balance, and checkpoints.
//
// The reference: the steady uniform shear flow of the chi-scaled Boltzmann equation (density model
// "chi": the equation DSMC solves, whose momentum flux is the kinetic one) at Grad's level (the BGK
// model has the same second moments). Grad's level misses the Boltzmann gas by known amounts,
// measured with an independent DSMC (theory/derivations/shear_dsmc.py, docs/theory.md section 15;
// 3D, r = 0.7): theory/DSMC - 1 = -5.2% (a*), +5.5% (eta*), +0.5% (P*_xx), +2.3% (P*_yy), -3.1%
// (P*_zz), 0.0% (P*_xy). The check is measured = theory / (1 + gap) within |gap|/3 + 0.5% (the
// uncertainty of the gap itself: that DSMC's statistics and time-step extrapolation, docs/theory.md
// "Tolerances for validation") plus 3 standard errors of this run (10 blocks of the steady part).
// A theory at r = 0.65 or 0.75, or the shear's sign reversed, fails it (asserted below for r, and
// found by hand for the sign: docs/dsmc.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "md/config/load.hpp"
#include "md/dsmc/instances.hpp"
#include "md/init/velocities.hpp"
#include "md/io/h5md.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/plan.hpp"
#include "tests/md/io/scratch_dir.hpp"
#include "tests/support/resume_test_support.hpp"
#include "theory/shear.hpp"

namespace haff::md::run {
namespace {

// a = 0.078 puts the steady temperature near T0 = 1 (a* of about 0.69 at r = 0.7), so that the
// state is steady after some 20 collisions per particle; averages over tau 40-120.
const char* shear_toml = R"(
[system]
d = 3
N = 20000
n = 0.02
seed = 3
solver = "dsmc"
boundary = "lees-edwards"
shear_rate = 0.078
[equilibration]
tau = 5.0
[production]
r = 0.7
tau_max = 120.0
[sampling]
observables = ["time", "temperature", "pressure_tensor", "pressure_tensor_kinetic", "shear_state"]
tau_w = []
[sampling.tau]
spacing = "linear"
start = 0.0
points = 121
[ensemble]
realisations = 2
threads = 2
[checkpoint]
interval = 0.0
)";

using testing::series;

struct Estimate {
  double mean = 0.0, error = 0.0;
};

// Mean over the points from `first` on of values[k * stride + offset] and its standard error from
// 10 consecutive blocks.
Estimate blocked(const std::vector<double>& values, std::size_t stride, std::size_t offset, std::size_t first,
                 std::size_t points) {
  std::vector<double> x;
  for (std::size_t k = first; k < points; ++k) x.push_back(values[k * stride + offset]);
  const std::size_t blocks = 10, per = x.size() / blocks;
  std::vector<double> means;
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0.0;
    for (std::size_t k = b * per; k < (b + 1) * per; ++k) s += x[k];
    means.push_back(s / static_cast<double>(per));
  }
  Estimate e;
  for (double m : means) e.mean += m / blocks;
  double v = 0.0;
  for (double m : means) v += (m - e.mean) * (m - e.mean);
  e.error = std::sqrt(v / (blocks - 1) / blocks);
  return e;
}

struct Measured {
  Estimate a_star, eta_star, eta_star_total, zeta_star, P_xx, P_yy, P_zz, P_xy, balance;
};

Measured measure(const io::EnsembleResults& results) {
  const std::size_t points = 121, first = 40;
  const auto T = series(results, "temperature").values.summarise();
  const auto Pk = series(results, "pressure_tensor_kinetic").values.summarise();
  const auto s = series(results, "shear_state").values.summarise();
  // P*_ij = P_ij / (n T) per point, then blocked.
  std::vector<double> reduced(points * 9);
  for (std::size_t k = 0; k < points; ++k)
    for (std::size_t ab = 0; ab < 9; ++ab) reduced[9 * k + ab] = Pk.mean[9 * k + ab] / (0.02 * T.mean[k]);
  // The energy balance a*^2 eta* - (d/2) zeta* per point (kinetic P_xy: DSMC's momentum flux).
  std::vector<double> balance(points);
  for (std::size_t k = 0; k < points; ++k) {
    const double a = s.mean[4 * k], eta = s.mean[4 * k + 2], zeta = s.mean[4 * k + 3];
    balance[k] = a * a * eta - 1.5 * zeta;
  }
  Measured m;
  m.a_star = blocked(s.mean, 4, 0, first, points);
  m.eta_star_total = blocked(s.mean, 4, 1, first, points);
  m.eta_star = blocked(s.mean, 4, 2, first, points);
  m.zeta_star = blocked(s.mean, 4, 3, first, points);
  m.P_xx = blocked(reduced, 9, 0, first, points);
  m.P_yy = blocked(reduced, 9, 4, first, points);
  m.P_zz = blocked(reduced, 9, 8, first, points);
  m.P_xy = blocked(reduced, 9, 1, first, points);
  m.balance = blocked(balance, 1, 0, first, points);
  return m;
}

// Whether every quantity agrees with the theory at restitution r within its gap (above).
bool agrees(const Measured& m, double r, std::string& report) {
  const auto t = theory::uniform_shear_state(3, r, theory::packing_fraction(3, 0.02), theory::ShearModel::grad,
                                             theory::ShearDensityModel::chi);
  struct Row {
    const char* name;
    Estimate measured;
    double theory, gap;
  };
  const Row rows[] = {{"a*", m.a_star, t.a_star, -0.052}, {"eta*", m.eta_star, t.eta_star, 0.055},
                      {"P*_xx", m.P_xx, t.Pk_xx, 0.005},  {"P*_yy", m.P_yy, t.Pk_yy, 0.023},
                      {"P*_zz", m.P_zz, t.Pk_zz, -0.031}, {"P*_xy", m.P_xy, t.Pk_xy, 0.0}};
  bool ok = true;
  for (const Row& row : rows) {
    const double expected = row.theory / (1.0 + row.gap);
    const double tolerance = (std::abs(row.gap) / 3.0 + 0.005) * std::abs(expected) + 3.0 * row.measured.error;
    const bool in = std::abs(row.measured.mean - expected) <= tolerance;
    ok = ok && in;
    report += fmt::format(
        "r = {}: {} measured {:.4f} +- {:.4f}, theory {:.4f}, theory/(1 + gap) {:.4f}, tolerance "
        "{:.4f}{}\n",
        r, row.name, row.measured.mean, row.measured.error, row.theory, expected, tolerance, in ? "" : "  OUTSIDE");
  }
  return ok;
}

class ShearRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto c = config::load_string(shear_toml, "shear.toml").config;
    results_ = new io::EnsembleResults(run_ensemble(c).results);
  }
  static void TearDownTestSuite() {
    delete results_;
    results_ = nullptr;
  }
  static io::EnsembleResults* results_;
};
io::EnsembleResults* ShearRun::results_ = nullptr;

TEST_F(ShearRun, SteadyStateMatchesKineticTheoryWithinItsKnownGap) {
  const Measured m = measure(*results_);
  std::string report;
  EXPECT_TRUE(agrees(m, 0.7, report)) << report;
  // The tolerance tells neighbouring restitutions apart: a theory for another r fails.
  std::string other;
  EXPECT_FALSE(agrees(m, 0.65, other)) << other;
  EXPECT_FALSE(agrees(m, 0.75, other)) << other;
  // Beyond both levels: the anisotropy P_zz > P_yy that Grad and BGK lack (0.042 by the other DSMC).
  EXPECT_GT(m.P_zz.mean - m.P_yy.mean, 0.03) << report;
  std::cout << report << other;
}

// In the steady state the shear work balances the collisional loss exactly, a P_xy = -(d/2) n T zeta
// with zeta from the energy the collisions remove (counters().energy_loss): a*^2 eta* = (d/2) zeta*.
// Averaged over the steady part it holds up to the change of T over the window relative to the
// energy dissipated, (T_end - T_start)/(T zeta dt) ~ sqrt(2/(3N))/18 = 3e-4 at N = 2 10^4, plus the
// sampling of a continuous P_xy at discrete points: tolerance 3e-3 of (d/2) zeta* plus 3 standard
// errors. With the shear's sign reversed it would be off by 2 (d/2) zeta*.
TEST_F(ShearRun, EnergyBalanceIsExactInTheSteadyState) {
  const Measured m = measure(*results_);
  EXPECT_NEAR(m.balance.mean, 0.0, 3e-3 * 1.5 * m.zeta_star.mean + 3.0 * m.balance.error)
      << "a*^2 eta* - (d/2) zeta* = " << m.balance.mean << " +- " << m.balance.error
      << ", (d/2) zeta* = " << 1.5 * m.zeta_star.mean;
  // The collisional part of DSMC's tensor (its impacts' contact vectors): the homogeneous Enskog
  // transfer, of order 2 (1 + r) phi chi = 3.7% of n T, adds to -P_xy.
  EXPECT_GT(m.eta_star_total.mean, m.eta_star.mean);
  EXPECT_LT(m.eta_star_total.mean, 1.05 * m.eta_star.mean);
  std::cout << "energy balance a*^2 eta* - (d/2) zeta* = " << m.balance.mean << " +- " << m.balance.error
            << " against (d/2) zeta* = " << 1.5 * m.zeta_star.mean << "\n";
}

// Interrupted in equilibration and in production and resumed from its checkpoint, a sheared run
// gives the uninterrupted results bit for bit.
TEST(ShearCheckpoint, InterruptedAndResumedEqualsUninterrupted) {
  io::test::ScratchDir dir;
  const auto c = config::load_string(shear_toml, "shear.toml",
                                     {"system.N=2000", "production.tau_max=30.0", "sampling.tau.points=31"})
                     .config;
  RunOptions plain;
  plain.threads = 1;
  const EnsembleRun reference = run_ensemble(c, plain);
  const auto [saved, done] = testing::interrupt_and_resume(c, dir.path() / "shear.checkpoint", 700, 60000);
  bool sheared = false;  // a realisation stopped in production carries the shear's state
  for (const auto& [r, state] : saved.in_flight) sheared = sheared || state.has("dsmc/shear");
  EXPECT_TRUE(sheared);
  EXPECT_TRUE(done.results == reference.results);
}

// The trajectory does not depend on where the run stops or on what observes it: the rebases of the
// shear streaming are on their own schedule (md/dsmc/shear_streaming.hpp), the view streams a copy.
TEST(ShearSimulation, StopsAndObserversLeaveTheTrajectoryAlone) {
  using Sim = dsmc::Simulation<3, dsmc::HardSphereKernel<3>>;
  dsmc::Parameters p;
  p.restitution = 0.7;
  p.seed = 9;
  const auto v = draw_velocities<3>(1000, VelocityDistribution::gaussian, 1.0, 1.0, 9, 0);
  Sim straight(v, p);
  straight.start_shear(0.1);
  straight.run(StopCondition::at_tau(20.0));
  Sim split(v, p);
  split.start_shear(0.1);
  struct Probe final : Observer<3> {
    double next = 0.5;
    double temperature = 0.0;
    [[nodiscard]] double next_time() const override { return next; }
    void sample(const View<3>& view, Clock) override {
      temperature = view.temperature();
      next += 0.37;
    }
  } probe;
  split.add_observer(probe);
  for (double tau : {1.0, 4.5, 11.0, 20.0}) split.run(StopCondition::at_tau(tau));
  EXPECT_GT(probe.temperature, 0.0);
  EXPECT_EQ(split.time(), straight.time());
  EXPECT_TRUE(split.velocities() == straight.velocities());
  // Checkpoint mid-way: the restored copy continues bit for bit.
  Sim restored(split.save_state());
  split.run(StopCondition::at_tau(30.0));
  restored.run(StopCondition::at_tau(30.0));
  EXPECT_TRUE(restored.velocities() == split.velocities());
  EXPECT_EQ(restored.time(), split.time());
  // Sheared: the temperature grows from T0 = 1 towards its steady value (a* = 0.69 -> T = 1.6 at a = 0.1).
  EXPECT_GT(split.view().temperature(), 1.2);
}

}  // namespace
}  // namespace haff::md::run
