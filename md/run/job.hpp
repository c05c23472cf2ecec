#pragma once
// What a program that runs a configuration end to end needs around the ensemble (md/run/ensemble.hpp),
// written once for `haff run` and for any other driver: the files the run writes, checked and
// locked before any work; a progress line; keeping the finished work when the output cannot be
// written; and the one-line summary.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "md/config/config.hpp"
#include "md/io/file_guard.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/ensemble.hpp"

namespace haff::md::run {

// "12s", "3m 05s", "2h 10m"; "?" for a negative or unknown duration.
std::string duration_text(double seconds);

// One progress report as one line (without a prefix): where the first running realisation is,
// how many are done, the rate, the fraction and the estimated time left.
std::string progress_text(const config::RunConfig& config, const EnsembleProgress& progress);

// An output or checkpoint file that exists and may not be replaced.
class RunFileExists : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The files of one process of a run. A fresh run takes them from its configuration; a resumed one
// continues the checkpoint it was given (that file, not checkpoint.path, is replaced and removed)
// and writes the output where the interrupted run would have (resumed_output_path).
struct RunPaths {
  std::filesystem::path output;           // the output file (written by rank 0)
  std::filesystem::path checkpoint_base;  // checkpoint.path, or the checkpoint given to --resume
  std::filesystem::path checkpoint;       // this process's file: the base, or its MPI rank's
};
RunPaths fresh_run_paths(const config::RunConfig& config, std::int64_t rank, std::int64_t ranks);
RunPaths resumed_run_paths(const RunCheckpoint& checkpoint, const std::filesystem::path& given, std::int64_t rank,
                           std::int64_t ranks);

// The output and checkpoint files of a run, locked against another run writing them at the same
// time for as long as this object lives; stray temporaries of killed runs of these paths are
// removed under the locks.
class RunFiles {
 public:
  // Throws io::Error (naming the key output.path or checkpoint.path) when a path cannot be
  // written or is locked by another run, or when a file at the checkpoint's path is not a haff
  // checkpoint (haff never replaces or removes anything else, even with `force`), and
  // RunFileExists when a file exists and `force` is not set (the checkpoint only when not
  // resuming). `with_output` is false on the MPI ranks that do not write the output.
  RunFiles(const RunPaths& paths, bool with_output, bool force, bool resuming);

 private:
  std::optional<io::FileLock> output_lock_, checkpoint_lock_;
};

// The output could not be written (a full disk, a lost file system): the finished realisations go
// to the checkpoint, so that a resume writes the output without simulating again. Returns what
// happened, for the user; if the checkpoint cannot be written either, the previous one (if any)
// is still in place: it is replaced only by a complete one.
std::string keep_finished_work(const config::RunConfig& config, const EnsembleRun& run, const RunOptions& options,
                               const std::vector<std::int64_t>& assigned, const std::filesystem::path& checkpoint_file);

// Sample points the finished run never reached, one line per key: when more than one end is set
// (production.tau_max with t_max or collisions_max), whichever comes first ends the run, which
// the check cannot know beforehand; the points past it hold NaN with count 0, and this says so.
std::vector<std::string> unreached_sample_points(const config::RunConfig& config, const EnsembleRun& run);

// The summary of a finished run (the keys of `haff run --json`, docs/cli.md).
struct RunSummaryInputs {
  std::uint64_t collisions_here = 0;  // simulated by all processes in this call
  double wall_s = 0.0;
  std::uint64_t peak_rss_bytes = 0;
  std::int64_t threads = 1;
  std::int64_t ranks = 1;
  bool resumed = false;
  std::filesystem::path output;
};
nlohmann::json run_summary(const EnsembleRun& run, const RunSummaryInputs& inputs);

}  // namespace haff::md::run
