// Every registered recorder saves and restores its accumulators: a run stopped half-way, saved
// with the engine and restored into fresh recorders gives the same records, bit for bit, as the
// uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"
#include "md/observers/registry.hpp"
#include "md/observers/snapshots.hpp"
#include "md/run/plan.hpp"
#include "tests/md/observers/bitwise.hpp"

namespace haff::md {
namespace {

template <int D>
std::vector<std::unique_ptr<Recorder<D>>> all_recorders(const config::RunConfig& c) {
  std::vector<std::unique_ptr<Recorder<D>>> out;
  for (const auto& entry : observable_registry()) {
    RecorderSetup s;
    s.options = run::recorder_options(c);
    s.clock = Clock::tau;
    if (entry.kind == ObservableKind::two_time) {
      // Not 0: the spins start at zero, where the angular-velocity autocorrelation has no norm.
      s.waiting = {0.5, 2.0};
      s.lags = {0.0, 1.0, 2.0, 3.5};
    } else if (entry.kind == ObservableKind::histogram) {
      s.points = {0.0, 3.0, 6.0};
    } else {
      for (int k = 0; k <= 12; ++k) s.points.push_back(0.5 * k);
    }
    out.push_back(entry.make<D>(s));
  }
  out.push_back(std::make_unique<SnapshotRecorder<D>>(Clock::tau, std::vector<double>{1.0, 5.0}));
  return out;
}

template <int D>
void check_round_trip() {
  config::RunConfig c{};
  c.system.d = D;  // the box of the engine below, for the velocity-field observables
  c.system.N = 300;
  c.system.n = 0.05;
  c.sampling.structure.mesh = 8;
  c.system.boundary = config::Boundary::lees_edwards;  // shear_state's rate (the recorders only compute)
  c.system.shear_rate = 0.1;
  const auto init = make_initial_state<D>(300, 0.05, Placement::random, 1.0, 21);
  // Rough particles, so that every observable, rotational_temperature included, has samples.
  Engine<D, RoughSpheres<D>> whole(init, RoughSpheres<D>(0.9, 0.3));
  auto a = all_recorders<D>(c);
  for (auto& r : a) {
    r->start(whole.view());
    whole.add_observer(*r);
  }
  whole.run(StopCondition::at_tau(3.2));
  StateArrays saved = whole.save_state();
  for (std::size_t k = 0; k < a.size(); ++k) a[k]->save(saved, "recorder/" + std::to_string(k));
  whole.run(StopCondition::at_tau(6.0));

  Engine<D, RoughSpheres<D>> restored(saved, RoughSpheres<D>());
  auto b = all_recorders<D>(c);
  for (std::size_t k = 0; k < b.size(); ++k) {
    b[k]->load(saved, "recorder/" + std::to_string(k));
    restored.add_observer(*b[k]);
  }
  restored.run(StopCondition::at_tau(6.0));

  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto ra = a[k]->records(), rb = b[k]->records();
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t j = 0; j < ra.size(); ++j) {
      const std::string what = k < observable_registry().size() ? observable_registry()[k].name : "snapshots";
      EXPECT_TRUE(testing::bitwise_equal(ra[j].values, rb[j].values)) << what;
      EXPECT_TRUE(testing::bitwise_equal(ra[j].other_clock, rb[j].other_clock)) << what;
      std::size_t finite = 0;
      for (double v : ra[j].values) finite += std::isfinite(v) ? 1u : 0u;
      EXPECT_GT(finite, ra[j].values.size() / 2) << what << ": most samples are taken";
    }
  }
  const auto& sa = dynamic_cast<const SnapshotRecorder<D>&>(*a.back()).frames();
  const auto& sb = dynamic_cast<const SnapshotRecorder<D>&>(*b.back()).frames();
  ASSERT_EQ(sa.size(), 2u);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(sa[0].step, 150);  // tau = 1 with N = 300
}

TEST(RecorderState, RoundTripIsBitIdentical3D) {
  check_round_trip<3>();
}
TEST(RecorderState, RoundTripIsBitIdentical2D) {
  check_round_trip<2>();
}

}  // namespace
}  // namespace haff::md
