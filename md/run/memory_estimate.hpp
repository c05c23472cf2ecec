#pragma once
// The memory a run will need, estimated from its configuration alone (nothing is allocated, no
// grid is expanded), so that a run that cannot fit fails before any work with the estimate and
// the keys that drive it, instead of dying in the middle of its allocations.
//
// The estimate adds, in bytes: the particles of every realisation running at once (the engine's
// arrays, measured per particle, and a checkpoint copy of them), the recorders of a running
// realisation (the velocities and positions stored at each waiting time, the lag accumulators),
// the records of every realisation (one-time series, histograms, two-time functions; held in
// the ensemble tables, in a checkpoint copy and while the output is written), the particle
// snapshots of the first realisation, and the sample grids. It is meant to be within a factor of
// about two of the peak resident memory; the fixed cost of the program (a few tens of MB) is not
// counted.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "md/config/config.hpp"

namespace haff::md::run {

struct MemoryPart {
  std::string what;  // e.g. "particles of the running realisations"
  std::string keys;  // the keys that set it, with their values
  double bytes = 0.0;
};

struct MemoryEstimate {
  double bytes = 0.0;
  std::vector<MemoryPart> parts;  // largest first

  // "about 1.2 GB: particles of the running realisations 1.1 GB (system.N = ..., ...); ..."
  [[nodiscard]] std::string text() const;
  // The parts above 5% of the total (at least one): "particles of ... 1.1 GB (system.N = ...); ..."
  [[nodiscard]] std::string parts_text() const;
};

// `realisations` is the number this process runs (an MPI rank's share).
MemoryEstimate estimate_memory(const config::RunConfig& config, std::int64_t realisations);

// The memory a run may still take, and what sets that bound.
struct MemoryRoom {
  double bytes = 0.0;
  std::string source;  // e.g. "available on this machine (MemAvailable in /proc/meminfo)"
};

// The least of: MemAvailable of /proc/meminfo, the room left under a cgroup (v2) memory limit, and
// the room left under this process's own limits, on its address space (RLIMIT_AS, `ulimit -v`:
// the limit less the address space in use and, for each of the `threads` threads a run starts, a
// reserve for its stack and its allocator arena, which count as address space from the start) and
// on its data (RLIMIT_DATA, `ulimit -d`: the limit less the data in use). Nothing when none is known.
std::optional<MemoryRoom> memory_room(std::int64_t threads = 1);

// "the run needs about 2 GB of memory, more than the 1 GB <source>. Most of it: ... Lower the keys
// named (or run fewer realisations at once: ensemble.threads, --realisations a:b)"
std::string does_not_fit_text(const MemoryEstimate& estimate, const MemoryRoom& room);

// "1.5 GB", "230 kB", "3.1e+06 TB"
std::string byte_text(double bytes);

}  // namespace haff::md::run
