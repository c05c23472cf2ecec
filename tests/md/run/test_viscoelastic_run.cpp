// The viscoelastic rule through the run driver: the equilibration is elastic and production takes
// production.viscoelastic_b, and an interrupted and resumed run equals the uninterrupted one.
#include <gtest/gtest.h>

#include <filesystem>

#include "md/config/load.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/ensemble.hpp"
#include "tests/md/io/scratch_dir.hpp"

namespace haff::md::run {
namespace {

const char* viscoelastic_toml = R"(
[system]
N = 200
n = 0.05
seed = 3
[equilibration]
tau = 5.0
[production]
rule = "viscoelastic"
viscoelastic_b = 0.3
tau_max = 20.0
[sampling]
observables = ["temperature", "collision_rate"]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 11
[sampling.histogram]
tau = []
[ensemble]
realisations = 2
)";

config::RunConfig viscoelastic_config(const std::vector<std::string>& overrides = {}) {
  return config::load_string(viscoelastic_toml, "viscoelastic.toml", overrides).config;
}

const io::OneTimeSeries& temperature(const EnsembleRun& run) {
  for (const auto& s : run.results.observables)
    if (s.name == "temperature") return s;
  throw std::logic_error("no temperature series");
}

TEST(ViscoelasticRun, ProductionTakesTheMaterialConstant) {
  RunOptions o;
  o.threads = 1;
  // b = 0 is elastic: the temperature stays at its equilibrated value to round-off.
  const auto elastic = run_ensemble(viscoelastic_config({"production.viscoelastic_b=0.0"}), o);
  const auto Te = temperature(elastic).values.summarise().mean;
  ASSERT_EQ(Te.size(), 11u);
  for (double T : Te) EXPECT_NEAR(T / Te.front(), 1.0, 1e-12);
  // b = 0.3 (r = 0.72 at the thermal impact speed) cools the gas, and more slowly as it cools.
  const auto cooling = run_ensemble(viscoelastic_config(), o);
  const auto T = temperature(cooling).values.summarise().mean;
  EXPECT_NEAR(T.front(), Te.front(), 1e-15);  // the same equilibration
  for (std::size_t k = 1; k < T.size(); ++k) EXPECT_LT(T[k], T[k - 1]);
  EXPECT_LT(T.back(), 0.2 * T.front());
}

TEST(ViscoelasticRun, InterruptedAndResumedEqualsUninterrupted) {
  const auto c = viscoelastic_config({"production.t_c=1e-4"});
  RunOptions plain;
  plain.threads = 1;
  const auto reference = run_ensemble(c, plain);
  io::test::ScratchDir dir;
  RunOptions o;
  o.threads = 1;
  o.chunk_events = 250;
  o.checkpoints = true;
  o.checkpoint_path = dir.path() / "run.checkpoint";
  o.interrupt_after_events = 9000;  // inside production of the first realisation
  const auto first = run_ensemble(c, o);
  ASSERT_TRUE(first.interrupted);
  RunCheckpoint saved = read_checkpoint(*o.checkpoint_path);
  RunOptions resume = o;
  resume.interrupt_after_events = 0;
  resume.resume = &saved;
  const auto done = run_ensemble(c, resume);
  ASSERT_FALSE(done.interrupted);
  EXPECT_TRUE(done.results == reference.results);
}

}  // namespace
}  // namespace haff::md::run
