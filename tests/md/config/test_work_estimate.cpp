// The work estimate of md/config/work_estimate.hpp: about right where it was measured, and
// infinite where a run can never finish.
#include <gtest/gtest.h>

#include "md/config/load.hpp"
#include "md/config/work_estimate.hpp"

namespace haff::md::config {
namespace {

RunConfig quick(const std::vector<std::string>& sets = {}) {
  return load_file(HAFF_SOURCE_DIR "/data/configs/free_cooling_quick.toml", sets).config;
}

double collisions(const RunConfig& c) {
  const double tau = c.equilibration.tau + *c.production.tau_max;
  return static_cast<double>(c.ensemble.realisations) * static_cast<double>(c.system.N) * tau / 2.0;
}

// docs/engine.md measures 14.4 events per collision at n = 0.02 in 3D (13.3 cell crossings); the
// estimate is an order of magnitude, and is held to within 20% of that here.
TEST(WorkEstimate, EventsPerCollisionNearTheMeasuredOne) {
  const auto c = quick();
  const double per_collision = estimate_work(c).events / collisions(c);
  EXPECT_GT(per_collision, 14.4 / 1.2);
  EXPECT_LT(per_collision, 14.4 * 1.2);
}

// DSMC has no cell crossings: one event per collision.
TEST(WorkEstimate, DsmcCountsCollisions) {
  const auto c = quick({"system.solver=\"dsmc\""});
  EXPECT_NEAR(estimate_work(c).events / collisions(c), 1.0, 1e-12);
}

TEST(WorkEstimate, RunsThatCanNeverFinishAreRefused) {
  EXPECT_TRUE(unfinishable_run_error(quick()).empty());
  EXPECT_TRUE(long_run_warning(quick()).empty());
  // The check refuses these when loading, so the loaded configuration is changed afterwards.
  auto tiny = quick();
  tiny.system.sigma = 1e-300;
  EXPECT_GT(estimate_work(tiny).events, unfinishable_events);
  EXPECT_NE(unfinishable_run_error(tiny).find("system.sigma"), std::string::npos) << unfinishable_run_error(tiny);
  auto kicks = quick({"thermostat.kind=\"white_noise\""});
  EXPECT_TRUE(unfinishable_run_error(kicks).empty()) << unfinishable_run_error(kicks);  // the default dt
  kicks.thermostat.dt = 1e-300;
  EXPECT_GT(estimate_work(kicks).events, unfinishable_events);
  EXPECT_NE(unfinishable_run_error(kicks).find("thermostat.dt"), std::string::npos) << unfinishable_run_error(kicks);
}

}  // namespace
}  // namespace haff::md::config
