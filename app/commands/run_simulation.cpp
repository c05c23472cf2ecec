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

// Set by the signal handler, read by the ensemble's supervising thread. A lock-free atomic is
// async-signal-safe; the handler does nothing else. A second signal ends the process at once.
std::atomic<bool> interrupt_requested{false};
volatile std::sig_atomic_t interrupting_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt(int signal_number) {
  if (interrupt_requested.load()) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  interrupting_signal = signal_number;
  interrupt_requested.store(true);
}

// Installs the handler for SIGINT and SIGTERM for the lifetime of the run.
class InterruptHandlers {
 public:
  InterruptHandlers() {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptHandlers() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::uint64_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports kilobytes
}

// A signal before the ensemble started: nothing was simulated, nothing is written.
int interrupted_before_start(bool root) {
  if (root) std::cerr << "haff run: interrupted during set-up, before any realisation ran; nothing was written\n";
  return 128 + (interrupting_signal != 0 ? static_cast<int>(interrupting_signal) : SIGINT);
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

int run_simulation(const std::optional<md::config::RunConfig>& given, const SimulationOptions& o) {
  // SIGINT and SIGTERM are caught from the start: a signal during set-up ends the run there.
  std::optional<InterruptHandlers> handlers;
  handlers.emplace();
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
  if (const auto available = md::run::available_memory_bytes(); available && memory.bytes > *available)
    return fail(fmt::format("the run needs about {} of memory, more than the {} available on this machine "
                            "(MemAvailable in /proc/meminfo). Most of it: {}. Lower the keys named (or run fewer "
                            "realisations at once: ensemble.threads, --realisations a:b)",
                            md::run::byte_text(memory.bytes), md::run::byte_text(*available), memory.parts_text()),
                1);
  if (interrupt_requested) return interrupted_before_start(root);

  const bool force = o.force || (o.resume && checkpoint.force);
  const std::filesystem::path checkpoint_base = *config.checkpoint.path;
  const auto checkpoint_file = md::run::checkpoint_path_for_rank(checkpoint_base, ranks.rank(), ranks.size());
  // The files this run writes: writable, and not written by another run at the same time. The lock
  // is held to the end.
  std::optional<md::run::RunFiles> files;
  try {
    files.emplace(config, checkpoint_file, root, force, o.resume.has_value());
  } catch (const md::run::RunFileExists& e) {
    return fail(e.what(), 1);
  } catch (const std::exception& e) {
    std::cerr << "haff run: " << e.what() << '\n';
    return 1;
  }

  md::run::RunOptions ro;
  ro.interrupt = &interrupt_requested;
  ro.checkpoints = true;
  ro.force = force;
  ro.rank = ranks.rank();
  ro.ranks = ranks.size();
  ro.checkpoint_path = checkpoint_file;
  ro.interrupt_after_events = o.interrupt_after_events;
  ro.progress_interval_s = o.progress_interval_s;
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

  if (interrupt_requested) return interrupted_before_start(root);
  md::run::EnsembleRun run;
  try {
    run = md::run::run_ensemble(config, ro);
  } catch (const std::exception& e) {
    std::cerr << "haff run: " << (ranks.size() > 1 ? fmt::format("rank {}: ", ranks.rank()) : "") << e.what() << '\n';
    if (ranks.size() > 1) ranks.abort(1);
    return 1;
  }
  // Writing the output is short; a signal now has its default effect again.
  handlers.reset();

  if (ranks.any(run.interrupted)) {
    // Every rank leaves a checkpoint, also one that had finished its share.
    if (!run.interrupted) md::run::write_checkpoint(checkpoint_file, md::run::checkpoint_of(config, run, ro, assigned));
    const auto finished = ranks.sum(run.totals.size());
    if (root)
      std::cerr << fmt::format(
          "haff run: interrupted; checkpoint written to {}{} ({} of {} realisations finished); continue with: haff "
          "run --resume {}\n",
          checkpoint_base.string(), ranks.size() > 1 ? fmt::format(".rank*-of-{}", ranks.size()) : "", finished,
          config.ensemble.realisations, checkpoint_base.string());
    return 128 + (interrupting_signal != 0 ? static_cast<int>(interrupting_signal) : SIGINT);
  }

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
      written = md::run::write_output(config, run, std::move(provenance), force, wall);
    } catch (const md::io::OutputKeptAside& e) {
      // The result is complete and safe under its kept name: the checkpoint is not needed.
      std::cerr << "haff run: " << e.what() << '\n';
      status = 1;
      kept_aside = true;
    } catch (const std::exception& e) {
      std::cerr << "haff run: writing the output failed: " << e.what() << '\n';
      status = 1;
      if (ranks.size() == 1)
        std::cerr << "haff run: " << md::run::keep_finished_work(config, run, ro, assigned, checkpoint_file) << '\n';
    }
  }
  if (kept_aside) {
    std::error_code ignored;
    std::filesystem::remove(checkpoint_file, ignored);
  }
  if (ranks.any(status != 0)) return 1;
  // The result is safe: the checkpoint has served its purpose.
  std::error_code ignored;
  std::filesystem::remove(checkpoint_file, ignored);

  if (root) {
    if (!o.quiet)
      std::cerr << fmt::format("haff run: wrote {} ({} realisations, {:.4g} collisions in {}, {:.3g} collisions/s)\n",
                               written.string(), run.totals.size(), static_cast<double>(collisions_here),
                               md::run::duration_text(wall), static_cast<double>(collisions_here) / wall);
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
