#pragma once
// The ensemble of a run: realisations [ensemble.first, first + realisations) (or a given subset,
// e.g. one MPI rank's share) on a pool of threads, each from its own random stream keyed on
// (seed, realisation), their records reduced in realisation order, so that the result is the same
// bit for bit whatever the number of threads, ranks or interruptions.
//
// The calling thread supervises: it reports progress, writes a checkpoint every
// checkpoint.interval wall seconds (each running realisation deposits its state at its next
// chunk of events, the others are finished or not started), and when `interrupt` is raised (a
// signal handler's flag) it stops every running realisation at its next chunk, writes the
// checkpoint and returns with `interrupted` set. Given the checkpoint back as `resume`, the run
// continues and gives the same results as an uninterrupted one.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/results.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/realisation.hpp"

namespace haff::md::run {

struct EnsembleProgress {
  double wall_s = 0.0;                       // since this process started the ensemble
  std::int64_t realisations = 0;             // assigned to this process
  std::int64_t finished = 0;                 // of those, including any finished before a resume
  std::vector<RealisationProgress> running;  // ascending realisation
  std::uint64_t collisions = 0;              // simulated by this process so far (both phases)
  double collisions_per_s = 0.0;             // since the previous report
  double fraction = 0.0;                     // estimated share of the whole job done
  double eta_s = -1.0;                       // estimated seconds left; < 0 when unknown
  bool checkpoint_written = false;           // a checkpoint was written since the previous report
};

struct RunOptions {
  std::optional<std::int64_t> threads;                    // default ensemble.threads
  std::optional<std::vector<std::int64_t>> realisations;  // default the configuration's range
  // Progress reports, from the calling thread, every progress_interval_s.
  std::function<void(const EnsembleProgress&)> progress;
  double progress_interval_s = 2.0;
  // Raised asynchronously (a signal handler): checkpoint and stop.
  const std::atomic<bool>* interrupt = nullptr;
  // Checkpoint files: periodic every checkpoint.interval seconds (0: never) and on interrupt.
  // Off by default, so that a program running ensembles writes no files it did not ask for;
  // without them an interrupt still stops the run (interrupted = true) but nothing is kept.
  bool checkpoints = false;
  std::optional<std::filesystem::path> checkpoint_path;  // default checkpoint.path
  std::optional<std::filesystem::path> output_path;      // recorded in checkpoints; default output.path
  bool force = false;                     // recorded in checkpoints: the resumed run may replace the output
  std::int64_t rank = 0, ranks = 1;       // recorded in checkpoints (MPI)
  const RunCheckpoint* resume = nullptr;  // continue this checkpoint (its configuration wins)
  // Test hook: behave as if interrupted once this process has simulated this many events.
  std::uint64_t interrupt_after_events = 0;
  // Test hook: called from a realisation's thread between two chunks of events, with where it is
  // (e.g. to raise a real signal in a known phase).
  std::function<void(const RealisationProgress&)> between_chunks;
  std::uint64_t chunk_events = 0;  // see RealisationOptions
};

struct EnsembleRun {
  io::EnsembleResults results;                       // every finished realisation's records
  std::vector<Snapshot> snapshots;                   // of the first realisation
  std::map<std::int64_t, RealisationTotals> totals;  // per finished realisation
  bool interrupted = false;                          // stopped early (the checkpoint, if any, holds the rest)
  std::optional<std::filesystem::path> checkpoint;   // the checkpoint written on interrupt
  double wall_s = 0.0;                               // of this call
  std::uint64_t collisions = 0, events = 0;          // simulated in this call (both phases)
};

// The realisations of a configuration: first .. first + realisations - 1.
std::vector<std::int64_t> realisations_of(const config::RunConfig& config);

// Throws Unavailable for a configuration this build cannot run, and the first error of a
// realisation (lowest index), e.g. InelasticCollapse.
EnsembleRun run_ensemble(const config::RunConfig& config, const RunOptions& options = {});

// The checkpoint an interrupted or partial ensemble amounts to (e.g. for an MPI rank that
// finished while another was interrupted).
RunCheckpoint checkpoint_of(const config::RunConfig& config, const EnsembleRun& run, const RunOptions& options,
                            const std::vector<std::int64_t>& assigned);

}  // namespace haff::md::run
