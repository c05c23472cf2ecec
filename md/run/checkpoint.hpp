#pragma once
// The checkpoint of a run: everything needed to continue it and produce the same output as an
// uninterrupted run. A realisation is in one of three states, and the checkpoint holds each
// accordingly:
//  - finished: its records (the ensemble tables), its totals and, for the first realisation, its
//    particle snapshots;
//  - in flight: its complete state at the moment it was deposited (engine StateArrays with the
//    rule, the thermostat and its random-stream counters, the recorders' accumulators including
//    the stored velocities of the waiting times, the phase and the equilibration totals);
//  - not started: nothing; it starts afresh from (seed, realisation) on resume, which gives the
//    same trajectory.
// Realisations are independent, so deposits taken at different moments still make one
// consistent checkpoint. The file is written with md/io's CheckpointWriter (atomic replace).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/config/config.hpp"
#include "md/io/results.hpp"
#include "md/observers/snapshots.hpp"
#include "md/run/realisation.hpp"

namespace haff::md::run {

struct RunCheckpoint {
  config::RunConfig config;                          // resolved
  bool force = false;                                // the run may replace an existing output file
  std::int64_t rank = 0, ranks = 1;                  // MPI rank of the process that wrote it, and of how many
  std::vector<std::int64_t> assigned;                // realisations that process runs, ascending
  io::EnsembleResults finished;                      // records of the finished ones (layout of make_plan(config))
  std::map<std::int64_t, RealisationTotals> totals;  // of the finished ones
  std::vector<Snapshot> snapshots;                   // of the first realisation, once finished
  std::map<std::int64_t, StateArrays> in_flight;     // realisations stopped part-way
  std::string written_by;                            // haff version and commit (filled when read)
  // The output file as the writing process names it (empty: config.output.path). The checkpoint
  // stores it relative to its own directory (absolute if it was), so that a resume from another
  // working directory, or of a checkpoint renamed in place, writes where this run would have.
  std::filesystem::path output;
  std::string output_from_checkpoint;  // as stored (filled when read; empty in older checkpoints)
};

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint);
// Throws io::Error naming the file if it is not a haff run checkpoint or does not match the
// layout its own configuration gives.
RunCheckpoint read_checkpoint(const std::filesystem::path& path);

// The output file of the run that wrote `checkpoint`, resumed from the file `given` (the path given
// to --resume): the stored relative place next to that file; for checkpoints written before that
// place was stored, the output and checkpoint paths of the configuration taken relative to each
// other, or, when that cannot be known (an absolute path, or one with ".."), output.path as it is.
std::filesystem::path resumed_output_path(const RunCheckpoint& checkpoint, const std::filesystem::path& given);

// The checkpoint file of MPI rank `rank` of `ranks`: `base` itself for a single process,
// "<base>.rank<k>-of-<K>" otherwise.
std::filesystem::path checkpoint_path_for_rank(const std::filesystem::path& base, std::int64_t rank,
                                               std::int64_t ranks);

}  // namespace haff::md::run
