#pragma once
// What the ensemble tests that interrupt and resume share: a series of the results by name, and
// the run that is interrupted after a number of events, then resumed from its checkpoint. A
// resumed run must equal the uninterrupted one on one thread bit for bit (the caller compares).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "md/run/checkpoint.hpp"
#include "md/run/ensemble.hpp"

namespace haff::md::run::testing {

inline const io::OneTimeSeries& series(const io::EnsembleResults& r, const std::string& name) {
  const auto it =
      std::find_if(r.observables.begin(), r.observables.end(), [&](const auto& s) { return s.name == name; });
  if (it == r.observables.end()) throw std::runtime_error("no series " + name);
  return *it;
}

struct InterruptedRun {
  RunCheckpoint saved;  // the checkpoint the interrupted run wrote
  EnsembleRun done;     // the run resumed from it
};

// Runs `c` on two threads in chunks of `chunk_events`, interrupted after `interrupt_after`
// events with a checkpoint at `path`, then resumed from that checkpoint to the end.
inline InterruptedRun interrupt_and_resume(const config::RunConfig& c, const std::filesystem::path& path,
                                           std::uint64_t chunk_events, std::uint64_t interrupt_after) {
  RunOptions o;
  o.threads = 2;
  o.chunk_events = chunk_events;
  o.checkpoints = true;
  o.checkpoint_path = path;
  o.interrupt_after_events = interrupt_after;
  const EnsembleRun first = run_ensemble(c, o);
  EXPECT_TRUE(first.interrupted);
  InterruptedRun out{read_checkpoint(path), {}};
  EXPECT_FALSE(out.saved.in_flight.empty());
  RunOptions again = o;
  again.interrupt_after_events = 0;
  again.resume = &out.saved;
  out.done = run_ensemble(c, again);
  EXPECT_FALSE(out.done.interrupted);
  return out;
}

}  // namespace haff::md::run::testing
