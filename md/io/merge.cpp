#include "md/io/merge.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "md/config/serialise.hpp"
#include "md/io/h5md.hpp"

namespace haff::md::io {

namespace {
std::string range_text(const config::EnsembleConfig& e) {
  return fmt::format("realisations {}:{}", e.first, e.first + e.realisations);
}
}  // namespace

MergeReport merge_files(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                        bool force, const std::string& command_line, const std::function<void()>& while_writing) {
  if (inputs.empty()) throw Error("haff merge needs at least one input file");
  for (const auto& in : inputs)
    if (std::filesystem::exists(output) && std::filesystem::equivalent(in, output))
      throw Error(fmt::format("the output {} is also an input", output.string()));

  std::vector<StoredRun> runs;
  for (const auto& in : inputs) runs.push_back(read_run(in));
  std::sort(runs.begin(), runs.end(),
            [](const StoredRun& a, const StoredRun& b) { return a.config.ensemble.first < b.config.ensemble.first; });

  MergeReport report;
  report.output = output;
  const StoredRun& base = runs.front();
  for (const auto& run : runs) {
    // The records must be exactly the realisations the run's configuration says it ran.
    const auto& e = run.config.ensemble;
    const auto present = run.results.realisations();
    std::vector<std::int64_t> expected(static_cast<std::size_t>(e.realisations));
    for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = e.first + static_cast<std::int64_t>(i);
    if (!present.empty() && present != expected)
      throw Error(fmt::format("{} records {} realisations, but its configuration says {}", run.path.string(),
                              present.size(), range_text(e)));
    const auto diffs = config::differences(base.config, run.config, {"ensemble.", "output.", "checkpoint."});
    if (!diffs.empty()) {
      std::string list;
      for (const auto& d : diffs)
        list += fmt::format("\n  {}: {} in {}, {} in {}", d.key, d.a, base.path.string(), d.b, run.path.string());
      throw Error(fmt::format("{} and {} are not parts of the same ensemble; their configurations differ in:{}",
                              base.path.string(), run.path.string(), list));
    }
    if (run.provenance.git_commit != base.provenance.git_commit)
      report.warnings.push_back(fmt::format("{} was written by commit {}, {} by commit {}", base.path.string(),
                                            base.provenance.git_commit, run.path.string(), run.provenance.git_commit));
  }
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const auto& a = runs[i - 1].config.ensemble;
    const auto& b = runs[i].config.ensemble;
    const std::int64_t a_end = a.first + a.realisations;
    if (b.first < a_end)
      throw Error(fmt::format("{} ({}) and {} ({}) overlap: realisations {} to {} are in both",
                              runs[i - 1].path.string(), range_text(a), runs[i].path.string(), range_text(b), b.first,
                              std::min(a_end, b.first + b.realisations) - 1));
    if (b.first > a_end)
      throw Error(
          fmt::format("realisations {}:{} are in no input (between {} and {}); a merged ensemble must be "
                      "contiguous",
                      a_end, b.first, runs[i - 1].path.string(), runs[i].path.string()));
  }

  EnsembleResults results = base.results;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    try {
      merge_into(results, runs[i].results);
    } catch (const std::invalid_argument& e) {
      throw Error(fmt::format("cannot merge {} into {}: {}", runs[i].path.string(), base.path.string(), e.what()));
    }
  }

  // The configuration a single run over all realisations would have stored.
  config::RunConfig merged = base.config;
  merged.ensemble.first = base.config.ensemble.first;
  merged.ensemble.realisations = 0;
  for (const auto& run : runs) merged.ensemble.realisations += run.config.ensemble.realisations;
  merged.output.path = output.string();
  merged.checkpoint.path = output.string() + ".checkpoint";

  Provenance provenance = Provenance::now(command_line);
  provenance.seed = merged.system.seed;
  provenance.first_realisation = merged.ensemble.first;
  provenance.realisations = merged.ensemble.realisations;
  for (const auto& run : runs) {
    Provenance p = run.provenance;
    p.source_path = run.path.string();
    provenance.inputs.push_back(std::move(p));
  }
  const auto start = std::chrono::steady_clock::now();
  H5mdWriter writer(merged, provenance, force);
  // Snapshots belong to the first realisation, which the lowest range holds.
  if (base.has_particles) writer.copy_particles_from(base.path);
  writer.write_results(results);
  if (while_writing) while_writing();
  writer.commit(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  report.first = merged.ensemble.first;
  report.realisations = merged.ensemble.realisations;
  return report;
}

}  // namespace haff::md::io
