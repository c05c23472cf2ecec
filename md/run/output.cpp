#include "md/run/output.hpp"

#include "md/io/h5md.hpp"

namespace haff::md::run {

std::filesystem::path write_output(const config::RunConfig& config, const EnsembleRun& run, io::Provenance provenance,
                                   bool force, double wall_time_s,
                                   const std::optional<std::filesystem::path>& destination) {
  provenance.seed = config.system.seed;
  provenance.first_realisation = config.ensemble.first;
  provenance.realisations = config.ensemble.realisations;
  provenance.notes.emplace("random_streams",
                           "Random123 Philox keyed on (system.seed, realisation): realisation k draws its initial "
                           "state (and thermostat noise) from its own stream, whatever thread or rank runs it");
  provenance.notes.emplace("protocol",
                           "elastic equilibration (r = 1, no thermostat) to equilibration.tau, then tau = t = 0 "
                           "and production with the configured rule and thermostat");
  // The path was checked when the run started; a file that appeared there since is not replaced,
  // and the result is kept next to it under a name the error gives.
  io::H5mdWriter writer(config, std::move(provenance),
                        force ? io::AtomicOutput::IfExists::replace : io::AtomicOutput::IfExists::keep_aside,
                        destination.value_or(std::filesystem::path(config.output.path)));
  for (const auto& s : run.snapshots) writer.append_snapshot(s.step, s.time, s.tau, s.position, s.velocity);
  writer.write_results(run.results);
  const auto path = writer.path();
  writer.commit(wall_time_s);
  return path;
}

}  // namespace haff::md::run
