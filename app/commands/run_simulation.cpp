#include "app/commands/run_simulation.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/run_ranks.hpp"
#include "app/commands/run_signals.hpp"
#include "haff/git_commit.hpp"
#include "haff/version.hpp"
#include "md/io/atomic_file.hpp"
#include "md/io/file_guard.hpp"
#include "md/io/h5.hpp"
#include "md/io/provenance.hpp"
#include "md/run/checkpoint.hpp"
#include "md/run/engine_types.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/job.hpp"
#include "md/run/memory_estimate.hpp"
#include "md/run/output.hpp"
#include "md/stats/parallel.hpp"

namespace haff::app {

namespace {

std::uint64_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports kilobytes
}

// A signal before the ensemble started: nothing was simulated, nothing is written.
int interrupted_before_start(bool root) {
  if (root)
    std::cerr << "haff run: " << RunSignals::name(RunSignals::received())
              << " received during set-up, before any realisation ran; nothing was written\n";
  return RunSignals::exit_status();
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

int run_simulation(const std::optional<md::config::RunConfig>& given, const SimulationOptions& o, RunSignals& signals) {
  SignalHook hook(o.raise_signal);
  hook.at("setup");
  if (Ranks::launched_as_rank() && !Ranks::built_with_mpi()) {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (size != nullptr && std::string(size) != "1") {
      std::cerr << "haff run: started as one of " << size
                << " MPI ranks, but this haff was built without MPI (HAFF_HAVE_MPI is off); every rank would run "
                   "the whole ensemble. Rebuild with OpenMPI installed (libopenmpi-dev) or run one process.\n";
      return 1;
    }
  }
  Ranks ranks;
  const bool root = ranks.rank() == 0;
  auto fail = [&](const std::string& message, int status) {
    if (root || ranks.size() == 1) std::cerr << "haff run: " << message << '\n';
    return status;
  };
  const auto started = std::chrono::steady_clock::now();

  // The configuration and, when resuming, the checkpoint of this rank.
  md::run::RunCheckpoint checkpoint;
  md::config::RunConfig config;
  try {
    if (o.resume) {
      const auto file = md::run::checkpoint_path_for_rank(*o.resume, ranks.rank(), ranks.size());
      checkpoint = md::run::read_checkpoint(file);
      if (checkpoint.rank != ranks.rank() || checkpoint.ranks != ranks.size())
        return fail(fmt::format("{} was written by rank {} of {}; resume it with {} process{}", file.string(),
                                checkpoint.rank, checkpoint.ranks, checkpoint.ranks,
                                checkpoint.ranks > 1 ? fmt::format("es (mpirun -np {})", checkpoint.ranks) : ""),
                    1);
      const std::string here = fmt::format("haff {} (commit {})", haff::version, haff::git_commit);
      if (root && checkpoint.written_by != here)
        std::cerr << "haff run: warning: " << file.string() << " was written by " << checkpoint.written_by
                  << ", this is " << here << "; the continuation is exact only with the same build\n";
      config = checkpoint.config;
    } else {
      config = *given;
    }
    md::run::check_available(config);
  } catch (const md::run::Unavailable& e) {
    return fail(e.what(), 2);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  // Before any allocation that grows with the configuration: does it fit in memory?
  const std::int64_t share =
      o.resume ? static_cast<std::int64_t>(checkpoint.assigned.size())
               : (config.ensemble.realisations + ranks.size() - 1) / std::max<std::int64_t>(ranks.size(), 1);
  const auto memory = md::run::estimate_memory(config, share);
  const std::int64_t threads = std::min<std::int64_t>(md::stats::thread_count(config.ensemble.threads), share);
  const auto room = md::run::memory_room(threads);
  if (room && memory.bytes > room->bytes) return fail(md::run::does_not_fit_text(memory, *room), 1);
  if (RunSignals::requested()) return interrupted_before_start(root);

  const bool force = o.force || (o.resume && checkpoint.force);
  // A resumed run continues the checkpoint it was given and writes where the interrupted run
  // would have, whatever the working directory (md/run/job.hpp).
  const auto paths = o.resume ? md::run::resumed_run_paths(checkpoint, *o.resume, ranks.rank(), ranks.size())
                              : md::run::fresh_run_paths(config, ranks.rank(), ranks.size());
  // The files this run writes: writable, and not written by another run at the same time. The lock
  // is held to the end.
  std::optional<md::run::RunFiles> files;
  try {
    files.emplace(paths, root, force, o.resume.has_value());
  } catch (const md::run::RunFileExists& e) {
    return fail(e.what(), 1);
  } catch (const std::exception& e) {
    std::cerr << "haff run: " << e.what() << '\n';
    return 1;
  }

  md::run::RunOptions ro;
  ro.interrupt = &RunSignals::requested();
  ro.checkpoints = true;
  ro.force = force;
  ro.rank = ranks.rank();
  ro.ranks = ranks.size();
  ro.checkpoint_path = paths.checkpoint;
  ro.output_path = paths.output;
  ro.interrupt_after_events = o.interrupt_after_events;
  ro.progress_interval_s = o.progress_interval_s;
  if (hook.wants("equilibration") || hook.wants("production"))
    ro.between_chunks = [&hook](const md::run::RealisationProgress& p) { hook.at(md::run::name(p.phase)); };
  const std::vector<std::int64_t> assigned =
      o.resume ? checkpoint.assigned : ranks.share(md::run::realisations_of(config));
  if (o.resume)
    ro.resume = &checkpoint;
  else
    ro.realisations = assigned;
  if (!o.quiet && root)
    ro.progress = [&config](const md::run::EnsembleProgress& p) {
      std::cerr << "haff run: " << md::run::progress_text(config, p) << '\n';
    };

  if (RunSignals::requested()) return interrupted_before_start(root);
  signals.ensemble();
  md::run::EnsembleRun run;
  try {
    run = md::run::run_ensemble(config, ro);
  } catch (const std::bad_alloc&) {
    std::cerr << "haff run: " << (ranks.size() > 1 ? fmt::format("rank {}: ", ranks.rank()) : "")
              << fmt::format(
                     "out of memory: an allocation failed while the realisations ran (estimated need: {}{}). "
                     "Lower the keys of the largest parts: {}",
                     md::run::byte_text(memory.bytes),
                     room ? fmt::format("; room: {} {}", md::run::byte_text(room->bytes), room->source) : "",
                     memory.parts_text())
              << '\n';
    if (ranks.size() > 1) ranks.abort(1);
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "haff run: " << (ranks.size() > 1 ? fmt::format("rank {}: ", ranks.rank()) : "") << e.what() << '\n';
    if (ranks.size() > 1) ranks.abort(1);
    return 1;
  }
  // From here on the finished realisations exist only in this process until the output (or the
  // checkpoint) is written: a signal waits for that write.
  signals.finishing();

  if (ranks.any(run.interrupted)) {
    // Every rank leaves a checkpoint, also one that had finished its share.
    if (!run.interrupted)
      md::run::write_checkpoint(paths.checkpoint, md::run::checkpoint_of(config, run, ro, assigned));
    const auto finished = ranks.sum(run.totals.size());
    if (root)
      std::cerr << fmt::format(
          "haff run: interrupted; checkpoint written to {}{} ({} of {} realisations finished); continue with: haff "
          "run --resume {}\n",
          paths.checkpoint_base.string(), ranks.size() > 1 ? fmt::format(".rank*-of-{}", ranks.size()) : "", finished,
          config.ensemble.realisations, paths.checkpoint_base.string());
    return RunSignals::exit_status();
  }
  hook.at("output");

  const auto plan = md::run::make_plan(config);
  const std::uint64_t collisions_here = ranks.sum(run.collisions);
  const std::uint64_t peak = static_cast<std::uint64_t>(ranks.max(static_cast<double>(peak_rss_bytes())));
  ranks.gather(run, plan);
  std::filesystem::path written;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int status = 0;
  bool kept_aside = false;
  if (root) {
    try {
      auto provenance = md::io::Provenance::now(joined(o.command_line));
      provenance.notes.emplace("threads", std::to_string(md::stats::thread_count(config.ensemble.threads)));
      provenance.notes.emplace("mpi_ranks", std::to_string(ranks.size()));
      double busy = 0.0;
      for (const auto& [r, t] : run.totals) busy += t.wall_s;
      provenance.notes.emplace("realisation_wall_s_sum", fmt::format("{:.6g}", busy));
      if (o.resume) provenance.notes.emplace("resumed_from", o.resume->string());
      written = md::run::write_output(config, run, std::move(provenance), force, wall, paths.output);
    } catch (const md::io::OutputKeptAside& e) {
      // The result is complete and safe under its kept name: the checkpoint is not needed.
      std::cerr << "haff run: " << e.what() << '\n';
      status = 1;
      kept_aside = true;
    } catch (const std::exception& e) {
      std::cerr << "haff run: writing the output " << paths.output.string() << " failed: " << e.what() << '\n';
      status = 1;
      if (ranks.size() == 1)
        std::cerr << "haff run: " << md::run::keep_finished_work(config, run, ro, assigned, paths.checkpoint) << '\n';
    }
  }
  if (kept_aside) {
    std::error_code ignored;
    std::filesystem::remove(paths.checkpoint, ignored);
  }
  if (ranks.any(status != 0)) return 1;
  // The result is safe: the checkpoint has served its purpose.
  std::error_code ignored;
  std::filesystem::remove(paths.checkpoint, ignored);

  if (root) {
    if (!o.quiet)
      std::cerr << fmt::format("haff run: wrote {} ({} realisations, {:.4g} collisions in {}, {:.3g} collisions/s)\n",
                               written.string(), run.totals.size(), static_cast<double>(collisions_here),
                               md::run::duration_text(wall), static_cast<double>(collisions_here) / wall);
    for (const auto& w : md::run::unreached_sample_points(config, run)) std::cerr << "haff run: warning: " << w << '\n';
    if (RunSignals::received() != 0)
      std::cerr << fmt::format(
          "haff run: the output {} is complete; stopping on the {} received while it was "
          "written\n",
          written.string(), RunSignals::name(RunSignals::received()));
    if (o.json) {
      md::run::RunSummaryInputs in;
      in.collisions_here = collisions_here;
      in.wall_s = wall;
      in.peak_rss_bytes = peak;
      in.threads = md::stats::thread_count(config.ensemble.threads);
      in.ranks = ranks.size();
      in.resumed = o.resume.has_value();
      in.output = written;
      std::cout << md::run::run_summary(run, in).dump() << std::endl;
    }
  }
  return 0;
}

}  // namespace haff::app
