#pragma once
// The processes of one `haff run`: a single process, or the ranks of an MPI job
// (`mpirun -np K haff run ...`). Realisations are dealt out round-robin (rank k runs the
// realisations at positions k, k + K, ... of the range, so rank 0 always has the first one and its
// snapshots); at the end rank 0 gathers every rank's records and writes the one output file. Since
// the ensemble reduction runs in realisation order, the file is the same as a single process's.
//
// MPI is initialised only when the process was started by mpirun (or another PMI launcher) and
// haff was built with MPI (HAFF_HAVE_MPI); a plain `haff run` never touches MPI.

#include <cstdint>
#include <vector>

#include "md/run/ensemble.hpp"
#include "md/run/plan.hpp"

namespace haff::app {

class Ranks {
 public:
  Ranks();
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  // This rank's share of `all`.
  [[nodiscard]] std::vector<std::int64_t> share(const std::vector<std::int64_t>& all) const;

  [[nodiscard]] bool any(bool value) const;
  [[nodiscard]] double max(double value) const;
  [[nodiscard]] std::uint64_t sum(std::uint64_t value) const;
  void barrier() const;
  // Ends every rank of the job (after an error on one rank, the others would wait forever).
  [[noreturn]] void abort(int status) const;

  // Rank 0 receives the records and totals of every other rank into `run`; the others send theirs.
  void gather(md::run::EnsembleRun& run, const md::run::RunPlan& plan) const;

  // True when a launcher such as mpirun started this process as one rank of a job.
  static bool launched_as_rank();
  static bool built_with_mpi();

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace haff::app
