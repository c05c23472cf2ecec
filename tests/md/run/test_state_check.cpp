#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "md/run/ensemble.hpp"
#include "md/run/state_check.hpp"
#include "tests/md/io/scratch_dir.hpp"
#include "tests/md/run/run_config.hpp"

namespace haff::md::run {
namespace {

// Real states deposited by an interrupted run (both phases occur: the interrupt comes part-way).
const RunCheckpoint& interrupted() {
  static const RunCheckpoint c = [] {
    io::test::ScratchDir dir;
    RunOptions o;
    o.threads = 2;
    o.chunk_events = 250;
    o.checkpoints = true;
    o.checkpoint_path = dir.path() / "run.checkpoint";
    o.interrupt_after_events = 7000;
    run_ensemble(testing::small_config(), o);
    return read_checkpoint(dir.path() / "run.checkpoint");
  }();
  return c;
}

std::vector<double>& doubles(StateArrays& s, const std::string& name) {
  for (auto& e : s.entries())
    if (e.name == name) return std::get<std::vector<double>>(e.values);
  throw std::runtime_error("no entry " + name);
}

std::string error_of(const StateArrays& s) {
  try {
    check_resumed_state(interrupted().config, 7, s);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(StateCheck, RealStatesPass) {
  ASSERT_FALSE(interrupted().in_flight.empty());
  for (const auto& [r, s] : interrupted().in_flight) EXPECT_NO_THROW(check_resumed_state(interrupted().config, r, s));
  for (std::size_t f = 0; f < interrupted().snapshots.size(); ++f)
    EXPECT_NO_THROW(check_snapshot(interrupted().config, f, interrupted().snapshots[f]));
}

TEST(StateCheck, APositionOutsideTheBoxIsNamed) {
  StateArrays s = interrupted().in_flight.begin()->second;
  doubles(s, "particles/position")[3 * 5 + 1] = -0.05;
  const auto e = error_of(s);
  EXPECT_NE(e.find("realisation 7 is damaged: the position of particle 5 has component 1 = -0.05, outside the box"),
            std::string::npos)
      << e;
}

TEST(StateCheck, OverlappingParticlesAreFound) {
  StateArrays s = interrupted().in_flight.begin()->second;
  auto& x = doubles(s, "particles/position");
  auto& v = doubles(s, "particles/velocity");
  auto& t = doubles(s, "particles/local_time");
  // Particle 9 half a diameter from particle 2, both at the same time and velocity.
  for (int k = 0; k < 3; ++k) {
    x[3 * 9 + k] = x[3 * 2 + k];
    v[3 * 9 + k] = v[3 * 2 + k];
  }
  x[3 * 9] = std::fmod(x[3 * 9] + 0.5, testing::small_config().system.box_edges()[0]);
  t[9] = t[2];
  const auto e = error_of(s);
  EXPECT_NE(e.find("particles 2 and 9 overlap"), std::string::npos) << e;
}

TEST(StateCheck, NonFiniteValuesAreFound) {
  StateArrays s = interrupted().in_flight.begin()->second;
  doubles(s, "particles/velocity")[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(s).find("the velocity of particle 1 is nan"), std::string::npos) << error_of(s);
  StateArrays u = interrupted().in_flight.begin()->second;
  doubles(u, "particles/local_time")[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(u).find("the local time of particle 0 is inf"), std::string::npos) << error_of(u);
}

TEST(StateCheck, ASnapshotOutsideTheBoxIsNamed) {
  StateArrays state = interrupted().in_flight.begin()->second;
  Snapshot s{0, 1.0, 1.0, doubles(state, "particles/position"), doubles(state, "particles/velocity")};
  EXPECT_NO_THROW(check_snapshot(interrupted().config, 0, s));
  s.position[0] = 1e6;
  try {
    check_snapshot(interrupted().config, 0, s);
    FAIL() << "a snapshot position outside the box must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the position in snapshot 0 of particle 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace haff::md::run
