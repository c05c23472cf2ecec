#pragma once
// The simulation behind `haff run`, separate from the command-line handling in run.cpp: it runs
// the ensemble (md/run/), on several MPI ranks when launched by mpirun, reports progress,
// checkpoints on SIGINT/SIGTERM, writes the output file and the JSON summary.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands/run_signals.hpp"
#include "md/config/config.hpp"

namespace haff::app {

struct SimulationOptions {
  bool force = false;                               // replace an existing output file (and a stale checkpoint)
  bool quiet = false;                               // no progress on stderr
  bool json = false;                                // one JSON summary line on stdout at the end
  std::vector<std::string> command_line;            // for the provenance record
  std::optional<std::filesystem::path> resume;      // continue this checkpoint (its configuration is used)
  std::uint64_t interrupt_after_events = 0;         // test hook: act as on SIGINT after this many events
  std::optional<RunSignals::RaiseAt> raise_signal;  // test hook: raise a signal at a phase (run_signals.hpp)
  double progress_interval_s = 2.0;
};

// Exit status: 0 done; 1 error; 2 a valid configuration this build cannot run; 128 + signal (130
// for the test hook) interrupted with a checkpoint written (or, in set-up, with nothing to save).
// `signals` (installed by the caller before the configuration was loaded) stops the run, writes
// the checkpoint or defers, by phase.
int run_simulation(const std::optional<md::config::RunConfig>& config, const SimulationOptions& options,
                   RunSignals& signals);

}  // namespace haff::app
