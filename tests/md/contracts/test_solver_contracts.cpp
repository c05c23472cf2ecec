// Contracts every solver instance keeps, run on each rule and thermostat, on both engine schemes
// and on DSMC (solver_cases.hpp, generated from the rule and thermostat lists): a checkpoint round
// trip is bit-identical, observers are called exactly at the marks they request, the momentum
// stays zero through every action of a thermostat that removes the centre of mass, and an
// ensemble gives the same results on any number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "md/common/observer.hpp"
#include "md/rules/rule.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/plan.hpp"
#include "md/thermostats/thermostat.hpp"
#include "tests/md/contracts/solver_cases.hpp"
#include "tests/support/engine_test_support.hpp"

namespace haff::md::contracts {
namespace {

// Every member of the lists models its concept.
template <class... Rules>
constexpr bool all_model_rule(TypeList<Rules...>*) {
  return (CollisionRule<Rules> && ...);
}
template <int D, class... Thermostats>
constexpr bool all_model_thermostat(TypeList<Thermostats...>*) {
  return (ThermostatFor<Thermostats, D> && ...);
}
static_assert(all_model_rule(static_cast<Rules*>(nullptr)));
static_assert(all_model_thermostat<2>(static_cast<Thermostats<2>*>(nullptr)) &&
              all_model_thermostat<3>(static_cast<Thermostats<3>*>(nullptr)));

template <class C>
class SolverContract : public ::testing::Test {
 protected:
  using Sim = typename C::Sim;
  using Ops = run::SolverOps<Sim>;
  static constexpr int D = C::dimension;

  // Realisation 0 built as `haff run` builds it, equilibrated, then switched to production.
  std::unique_ptr<Sim> production() {
    const auto c = C::config();
    auto sim = Ops::build(c, 0);
    sim->run(StopCondition::at_tau(c.equilibration.tau));
    sim->reset_clock();
    Ops::start_production(*sim, c);
    sim->start_thermostat();
    return sim;
  }
};
TYPED_TEST_SUITE(SolverContract, Cases);

TYPED_TEST(SolverContract, CheckpointRoundTripIsBitIdentical) {
  auto a = this->production();
  a->run(StopCondition::at_tau(1.5));
  const StateArrays saved = a->save_state();
  auto b = TestFixture::Ops::restore(saved, TypeParam::config(), 0);
  testing::expect_identical(b->save_state(), saved);
  a->run(StopCondition::at_tau(4.0));
  b->run(StopCondition::at_tau(4.0));
  testing::expect_identical(a->save_state(), b->save_state());
}

// Records every call with the view's clocks; requests fixed tau and t points.
template <int D>
class MarkRecorder : public Observer<D> {
 public:
  std::vector<double> taus{0.25, 1.0, 1.0 + 1e-9, 2.5}, times{0.01, 0.05, 0.2};
  struct Call {
    Clock clock;
    double requested, time;
    std::uint64_t collisions;
  };
  std::vector<Call> calls;

  double next_tau() const override { return k_tau_ < taus.size() ? taus[k_tau_] : inf(); }
  double next_time() const override { return k_t_ < times.size() ? times[k_t_] : inf(); }
  void sample(const View<D>& view, Clock clock) override {
    const double requested = clock == Clock::tau ? taus[k_tau_++] : times[k_t_++];
    calls.push_back({clock, requested, view.time(), view.counters().collisions});
  }

 private:
  static double inf() { return std::numeric_limits<double>::infinity(); }
  std::size_t k_tau_ = 0, k_t_ = 0;
};
static_assert(ObserverFor<MarkRecorder<3>, 3>);

TYPED_TEST(SolverContract, ObserversAreCalledExactlyAtTheirMarks) {
  auto sim = this->production();
  MarkRecorder<TestFixture::D> rec;
  sim->add_observer(rec);
  sim->run(StopCondition::at_tau(3.0));
  const auto N = static_cast<std::int64_t>(sim->view().size());
  ASSERT_EQ(rec.calls.size(), rec.taus.size() + rec.times.size());
  for (const auto& c : rec.calls) {
    if (c.clock == Clock::tau) {
      // The smallest collision count C with 2 C / N >= tau (md/common/marks.hpp).
      EXPECT_EQ(static_cast<std::int64_t>(c.collisions), run::collisions_at_tau(c.requested, N)) << c.requested;
    } else {
      EXPECT_EQ(c.time, c.requested);  // exactly, not within round-off
    }
  }
}

// Samples the total momentum at every kick instant of a global thermostat (an observer at time t
// sees the state after the thermostat's action at t) and at collision marks in between.
template <int D>
class MomentumRecorder : public Observer<D> {
 public:
  explicit MomentumRecorder(std::vector<double> times) : times_(std::move(times)) {}
  double largest = 0.0, speed_scale = 0.0;
  std::size_t samples = 0;
  double next_time() const override {
    return k_ < times_.size() ? times_[k_] : std::numeric_limits<double>::infinity();
  }
  void sample(const View<D>& view, Clock) override {
    ++k_;
    ++samples;
    Vec<D> p{};
    double v2 = 0.0;
    for (std::size_t i = 0; i < view.size(); ++i) {
      const auto v = view.velocity(i);
      for (int k = 0; k < D; ++k) {
        p[k] += v[k];
        v2 += v[k] * v[k];
      }
    }
    for (int k = 0; k < D; ++k) largest = std::max(largest, std::abs(p[k]));
    speed_scale = std::max(speed_scale, std::sqrt(v2 / static_cast<double>(view.size())));
  }

 private:
  std::vector<double> times_;
  std::size_t k_ = 0;
};

TYPED_TEST(SolverContract, MomentumStaysZeroThroughEveryThermostatAction) {
  using Thermostat = typename TestFixture::Sim::thermostat_type;
  if constexpr (Thermostat::has_particle_events)
    GTEST_SKIP() << "Poisson kicks are not compensated: the total momentum is a documented random walk "
                    "(md/thermostats/white_noise_poisson.hpp)";
  auto sim = this->production();
  const auto c = TypeParam::config();
  // Every kick instant k dt of the first 40 kicks (with no thermostat: the same instants, as
  // collision-only checkpoints of the conservation).
  const double dt = c.thermostat.dt.value_or(0.01);
  std::vector<double> times;
  for (int k = 1; k <= 40; ++k) times.push_back(k * dt);
  MomentumRecorder<TestFixture::D> rec(times);
  sim->add_observer(rec);
  sim->run(StopCondition::at_time(times.back()));
  ASSERT_EQ(rec.samples, times.size());
  // Zero up to the round-off of N additions of velocities of size speed_scale.
  const double N = static_cast<double>(sim->view().size());
  EXPECT_LT(rec.largest, 64.0 * N * std::numeric_limits<double>::epsilon() * rec.speed_scale);
}

TYPED_TEST(SolverContract, EnsembleResultsDoNotDependOnTheThreadCount) {
  auto c = TypeParam::config();
  c.production.tau_max = 3.0;
  c.sampling.observables = {"time", "temperature", "velocity_moments"};
  run::RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run::run_ensemble(c, one);
  const auto b = run::run_ensemble(c, two);
  EXPECT_TRUE(a.results == b.results);
}

}  // namespace
}  // namespace haff::md::contracts
