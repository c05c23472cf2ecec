// The ensemble: the same result bit for bit on any number of threads, from subsets merged, and
// after interruptions and resumes from checkpoints (periodic or on interrupt).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "md/edmd/collapse.hpp"
#include "md/io/h5md.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/output.hpp"
#include "tests/md/io/scratch_dir.hpp"
#include "tests/md/run/run_config.hpp"

namespace haff::md::run {
namespace {

void expect_same_totals(const EnsembleRun& a, const EnsembleRun& b) {
  ASSERT_EQ(a.totals.size(), b.totals.size());
  for (const auto& [r, t] : a.totals) {
    auto u = b.totals.at(r);
    u.wall_s = t.wall_s;  // the only one allowed to differ
    EXPECT_EQ(t, u) << "realisation " << r;
  }
}

const EnsembleRun& reference() {
  static const EnsembleRun run = [] {
    RunOptions o;
    o.threads = 1;
    return run_ensemble(testing::small_config(), o);
  }();
  return run;
}

TEST(RunEnsemble, ResultsDoNotDependOnTheThreadCount) {
  const auto& one = reference();
  EXPECT_FALSE(one.interrupted);
  EXPECT_EQ(one.results.realisations(), (std::vector<std::int64_t>{0, 1, 2, 3}));
  for (std::int64_t threads : {2, 3}) {
    RunOptions o;
    o.threads = threads;
    o.chunk_events = 300;
    const auto many = run_ensemble(testing::small_config(), o);
    EXPECT_TRUE(many.results == one.results) << threads << " threads";
    EXPECT_EQ(many.snapshots, one.snapshots);
    expect_same_totals(one, many);
  }
}

TEST(RunEnsemble, SubsetsMergeIntoTheWholeEnsemble) {
  RunOptions a, b;
  a.realisations = {0, 2};
  b.realisations = {3, 1};
  auto part = run_ensemble(testing::small_config(), a);
  io::merge_into(part.results, run_ensemble(testing::small_config(), b).results);
  EXPECT_TRUE(part.results == reference().results);
}

TEST(RunEnsemble, InterruptedAndResumedEqualsUninterrupted) {
  io::test::ScratchDir dir;
  const auto path = dir.path() / "run.checkpoint";
  RunOptions o;
  o.threads = 2;
  o.chunk_events = 250;
  o.checkpoints = true;
  o.checkpoint_path = path;
  o.interrupt_after_events = 7000;  // part-way through the first two realisations
  const auto first = run_ensemble(testing::small_config(), o);
  ASSERT_TRUE(first.interrupted);
  ASSERT_TRUE(std::filesystem::exists(path));
  RunCheckpoint c = read_checkpoint(path);
  EXPECT_FALSE(c.in_flight.empty());
  EXPECT_LT(c.totals.size(), 4u);
  // Interrupt the resumed run once more, then finish it.
  RunOptions again = o;
  again.resume = &c;
  const auto second = run_ensemble(testing::small_config(), again);
  ASSERT_TRUE(second.interrupted);
  RunCheckpoint c2 = read_checkpoint(path);
  RunOptions last = o;
  last.interrupt_after_events = 0;
  last.resume = &c2;
  const auto done = run_ensemble(testing::small_config(), last);
  ASSERT_FALSE(done.interrupted);
  EXPECT_TRUE(done.results == reference().results);
  EXPECT_EQ(done.snapshots, reference().snapshots);
  expect_same_totals(reference(), done);
}

TEST(RunEnsemble, PeriodicCheckpointsChangeNothingAndCanBeResumed) {
  io::test::ScratchDir dir;
  const auto path = dir.path() / "periodic.checkpoint";
  RunOptions o;
  o.threads = 2;
  o.chunk_events = 100;
  o.checkpoints = true;
  o.checkpoint_path = path;
  // Checkpoints as often as the supervisor looks (every 50 ms at most): several during the run.
  const auto c = testing::small_config({"checkpoint.interval=1e-6", "equilibration.tau=40"});
  const auto run = run_ensemble(c, o);
  ASSERT_TRUE(std::filesystem::exists(path));
  RunOptions plain;
  const auto reference = run_ensemble(c, plain);
  EXPECT_TRUE(run.results == reference.results);
  RunCheckpoint saved = read_checkpoint(path);
  RunOptions resume;
  resume.resume = &saved;
  EXPECT_TRUE(run_ensemble(c, resume).results == reference.results);
}

TEST(RunEnsemble, WritesAFileThatReadsBackToTheSameResults) {
  io::test::ScratchDir dir;
  const auto c = testing::small_config({"output.path=" + (dir.path() / "out.h5").string()});
  const auto path = write_output(c, reference(), io::Provenance::now("test"), false, 1.0);
  const auto stored = io::read_run(path);
  // read_run lists the series in the file's (alphabetical) order.
  const auto& want = reference().results;
  ASSERT_EQ(stored.results.observables.size(), want.observables.size());
  ASSERT_EQ(stored.results.dynamics.size(), want.dynamics.size());
  for (const auto& w : want.observables) {
    const auto it = std::find_if(stored.results.observables.begin(), stored.results.observables.end(),
                                 [&](const auto& s) { return s.name == w.name; });
    ASSERT_NE(it, stored.results.observables.end()) << w.name;
    EXPECT_TRUE(*it == w) << w.name;
  }
  for (const auto& w : want.dynamics) {
    const auto it = std::find_if(stored.results.dynamics.begin(), stored.results.dynamics.end(),
                                 [&](const auto& s) { return s.name == w.name; });
    ASSERT_NE(it, stored.results.dynamics.end()) << w.name;
    EXPECT_TRUE(*it == w) << w.name;
  }
  EXPECT_TRUE(stored.has_particles);
  EXPECT_EQ(stored.config, c);
  EXPECT_THROW(write_output(c, reference(), io::Provenance::now("test"), false, 1.0), io::Error);  // no overwrite
  EXPECT_NO_THROW(write_output(c, reference(), io::Provenance::now("test"), true, 1.0));
}

TEST(RunEnsemble, TheLowestFailingRealisationsErrorIsReported) {
  // A TC-free strongly inelastic dense run collapses; every realisation fails, and the error is
  // realisation 0's whatever the thread count.
  const auto c = testing::small_config({"production.r=0.01", "system.n=0.6", "initial.placement=lattice",
                                        "production.tau_max=2000", "sampling.tau.points=2", "sampling.histogram.tau=[]",
                                        "sampling.tau_w=[]", "output.snapshots=[]", "sampling.t.spacing=none"});
  RunOptions o;
  o.threads = 2;
  // The run driver writes the advice, once (md/run/realisation.cpp).
  try {
    run_ensemble(c, o);
    FAIL() << "no collapse";
  } catch (const InelasticCollapse& e) {
    const std::string what = e.what();
    const auto first = what.find("Use the TC model");
    ASSERT_NE(first, std::string::npos) << what;
    EXPECT_EQ(what.find("Use the TC model", first + 1), std::string::npos) << what;
    EXPECT_EQ(what.find(InelasticCollapse::describe(e.details())), 0u) << what;
  }
}

}  // namespace
}  // namespace haff::md::run
