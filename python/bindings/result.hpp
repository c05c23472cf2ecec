#pragma once
// haff.Result on the C++ side: what `haff run` would write to its file (the resolved
// configuration, every series' per-realisation records, the snapshots of the first realisation),
// from a run in this process or read back from a file. write() goes through md/run's
// write_output, the same code as the command line, so the file is the one `haff run` writes.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "md/config/config.hpp"
#include "md/io/provenance.hpp"
#include "md/io/results.hpp"
#include "md/observers/snapshots.hpp"
#include "md/run/realisation.hpp"

namespace haff::python {

struct Result {
  md::config::RunConfig config;
  md::io::EnsembleResults results;
  std::vector<md::Snapshot> snapshots;
  std::map<std::int64_t, md::run::RealisationTotals> totals;  // of a run in this process
  std::optional<md::io::Provenance> provenance;               // of a file read back
  std::optional<std::filesystem::path> path;                  // of a file read back
  double wall_s = 0.0;
  std::string command_line;  // for the provenance of a written file

  // Writes the file `haff run` would have written, at `path` (config.output.path is set to it).
  std::filesystem::path write(const std::filesystem::path& path, bool force) const;
};

// A haff output file: configuration, records (read_run) and the snapshots in /particles/all.
Result read_result(const std::filesystem::path& path);

}  // namespace haff::python
