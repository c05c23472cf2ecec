#pragma once
// Writing an ensemble run to its result file (md/io's H5mdWriter: H5MD layout, atomic rename,
// no overwrite without `force`), for the CLI and for programs that drive runs themselves.

#include <filesystem>
#include <optional>

#include "md/config/config.hpp"
#include "md/io/provenance.hpp"
#include "md/run/ensemble.hpp"

namespace haff::md::run {

// Fills the provenance's seed and realisation range from the configuration and notes how the
// random streams are keyed; writes snapshots, results and provenance to `destination` (default
// config.output.path).
std::filesystem::path write_output(const config::RunConfig& config, const EnsembleRun& run, io::Provenance provenance,
                                   bool force, double wall_time_s,
                                   const std::optional<std::filesystem::path>& destination = std::nullopt);

}  // namespace haff::md::run
