#pragma once
// The result file of a run, following H5MD 1.1 (https://www.nongnu.org/h5md/h5md.html) where it
// applies; docs/output.md describes the layout. One file per run, written atomically.
//
//   /h5md                      version [1, 1]; author/name; creator/name, creator/version
//   /h5md/modules/units        version [1, 0], system = "reduced" (md/io/h5md_units.hpp)
//   /particles/all             snapshots of the first realisation (when output.snapshots is set):
//       box                    dimension, boundary = periodic; edges/{step, time, value}
//       position, velocity     {step, time, tau, value [frames][N][d]}, with H5MD unit attributes
//   /observables/<name>        one-time series on the tau grid: step, time, tau, value, error, count,
//                              and per realisation value_per_realisation, time_per_realisation, realisation
//   /observables/t_grid/<name> the same on the t grid (tau_per_realisation instead)
//   /dynamics/all/<name>       two-time functions: waiting_time, lag_time, value, error, count, ...
//   /parameters                config_toml, config/<section>/ attributes, provenance/

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "md/config/config.hpp"
#include "md/io/atomic_file.hpp"
#include "md/io/h5.hpp"
#include "md/io/provenance.hpp"
#include "md/io/results.hpp"

namespace haff::md::io {

class H5mdWriter {
 public:
  // Creates config.output.path under a temporary name (refusing an existing file unless `force`),
  // and writes /h5md and the resolved configuration at once. The provenance is completed and
  // written at commit().
  H5mdWriter(const config::RunConfig& config, Provenance provenance, bool force);
  // The same with the policy for an existing file given directly (AtomicOutput::IfExists).
  H5mdWriter(const config::RunConfig& config, Provenance provenance, AtomicOutput::IfExists if_exists);
  // The same, written to `destination` instead of config.output.path; the configuration stored is
  // unchanged (a resumed run writes where the interrupted one would have, from any directory).
  H5mdWriter(const config::RunConfig& config, Provenance provenance, AtomicOutput::IfExists if_exists,
             const std::filesystem::path& destination);
  ~H5mdWriter();
  H5mdWriter(const H5mdWriter&) = delete;
  H5mdWriter& operator=(const H5mdWriter&) = delete;

  // Appends one snapshot of the first realisation to /particles/all: positions and velocities as
  // N x d values each (particle-major, x y z x y z ...), at collision count `step`, time and tau.
  void append_snapshot(std::int64_t step, double time, double tau, std::span<const double> position,
                       std::span<const double> velocity);
  // Copies /particles/all from another output file (for merging); no-op if it has none. Other
  // groups under /particles (the MDAnalysis copy that files of haff 0.1 carried) are not copied.
  void copy_particles_from(const std::filesystem::path& other);

  // Writes every series: ensemble mean, standard error and count, and the per-realisation records
  // when config.output.per_realisation. Call once.
  void write_results(const EnsembleResults& results);

  // Records the wall time in the provenance, closes the file and moves it to its final name.
  void commit(double wall_time_s);

  [[nodiscard]] const std::filesystem::path& path() const { return output_->destination(); }
  [[nodiscard]] const std::filesystem::path& temporary_path() const { return output_->temporary(); }

 private:
  struct Snapshots;
  config::RunConfig config_;
  Provenance provenance_;
  std::unique_ptr<AtomicOutput> output_;
  h5::File file_;
  std::unique_ptr<Snapshots> snapshots_;
  bool results_written_ = false;
};

// A result file read back: its configuration, provenance and per-realisation records.
struct StoredRun {
  std::filesystem::path path;
  config::RunConfig config;
  std::string config_toml;
  Provenance provenance;
  EnsembleResults results;
  bool has_particles = false;
};

// Throws io::Error naming the file if it is not a haff output or lacks the per-realisation
// records (written with output.per_realisation = false), which exact merging needs.
StoredRun read_run(const std::filesystem::path& path);

}  // namespace haff::md::io
