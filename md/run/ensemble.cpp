#include "md/run/ensemble.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "md/run/engine_types.hpp"
#include "md/run/plan.hpp"
#include "md/stats/parallel.hpp"

namespace haff::md::run {

std::vector<std::int64_t> realisations_of(const config::RunConfig& c) {
  std::vector<std::int64_t> out;
  for (std::int64_t k = 0; k < c.ensemble.realisations; ++k) out.push_back(c.ensemble.first + k);
  return out;
}

namespace {

// The checkpoint of the finished part of a run (the caller adds the states in flight, if any).
RunCheckpoint finished_checkpoint(const config::RunConfig& config, const RunOptions& options,
                                  const std::vector<std::int64_t>& assigned, const io::EnsembleResults& results,
                                  const std::map<std::int64_t, RealisationTotals>& totals,
                                  const std::vector<Snapshot>& snapshots) {
  RunCheckpoint c;
  c.config = config;
  c.force = options.force;
  c.rank = options.rank;
  c.ranks = options.ranks;
  c.assigned = assigned;
  c.finished = results;
  c.totals = totals;
  c.snapshots = snapshots;
  return c;
}

}  // namespace

RunCheckpoint checkpoint_of(const config::RunConfig& config, const EnsembleRun& run, const RunOptions& options,
                            const std::vector<std::int64_t>& assigned) {
  return finished_checkpoint(config, options, assigned, run.results, run.totals, run.snapshots);
}

namespace {

using SteadyClock = std::chrono::steady_clock;

double seconds(SteadyClock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// `t` plus `s` seconds; never for s <= 0.
SteadyClock::time_point after(SteadyClock::time_point t, double s) {
  if (!(s > 0.0)) return SteadyClock::time_point::max();
  return t + std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(s));
}

// State shared by the workers and the supervising thread; guarded by `mutex` except the atomics.
struct Shared {
  std::mutex mutex;
  std::condition_variable changed;
  io::EnsembleResults results;
  std::vector<Snapshot> snapshots;
  std::map<std::int64_t, RealisationTotals> totals;
  // States to resume from (not started yet) and states deposited by running realisations.
  std::map<std::int64_t, StateArrays> states;
  struct Active {
    RealisationProgress progress;
    std::uint64_t generation = 0;  // of the last checkpoint request it deposited for
  };
  std::map<std::int64_t, Active> active;
  std::map<std::int64_t, std::exception_ptr> errors;  // real failures, by realisation
  std::uint64_t collisions = 0, events = 0;           // simulated in this call
  std::atomic<std::uint64_t> generation{0};           // periodic checkpoint requests so far
  std::atomic<bool> stop{false};
  std::uint64_t interrupt_after_events = 0;

  // Adds what a realisation simulated since its last report.
  void account(Active& a, std::uint64_t collisions_here, std::uint64_t events_here) {
    collisions += collisions_here - a.progress.collisions_here;
    events += events_here - a.progress.events_here;
    a.progress.collisions_here = collisions_here;
    a.progress.events_here = events_here;
    if (interrupt_after_events != 0 && events >= interrupt_after_events) stop = true;
  }
};

class Control final : public RealisationControl {
 public:
  explicit Control(Shared& s) : s_(s) {}
  Request poll(const RealisationProgress& p) override {
    std::lock_guard lock(s_.mutex);
    auto& a = s_.active[p.realisation];
    s_.account(a, p.collisions_here, p.events_here);
    a.progress = p;
    if (s_.stop) return Request::stop;
    if (s_.generation > a.generation) return Request::checkpoint;
    return Request::proceed;
  }
  void deposit(std::int64_t r, StateArrays state) override {
    std::lock_guard lock(s_.mutex);
    s_.states[r] = std::move(state);
    s_.active[r].generation = s_.generation;
    s_.changed.notify_all();
  }

 private:
  Shared& s_;
};

}  // namespace

EnsembleRun run_ensemble(const config::RunConfig& given, const RunOptions& options) {
  const auto start = SteadyClock::now();
  const config::RunConfig& config = options.resume ? options.resume->config : given;
  check_available(config);
  const RunPlan plan = make_plan(config);
  const std::vector<std::int64_t> assigned =
      options.resume ? options.resume->assigned : options.realisations.value_or(realisations_of(config));
  const std::filesystem::path checkpoint_path =
      options.checkpoint_path.value_or(std::filesystem::path(config.checkpoint.path.value_or("haff.checkpoint")));

  Shared s;
  s.interrupt_after_events = options.interrupt_after_events;
  if (options.resume) {
    s.results = options.resume->finished;
    s.totals = options.resume->totals;
    s.snapshots = options.resume->snapshots;
    s.states = options.resume->in_flight;
  } else {
    s.results = plan.layout;
  }
  std::vector<std::int64_t> todo;
  for (std::int64_t r : assigned)
    if (!s.totals.count(r)) todo.push_back(r);
  const double fraction_at_start =
      assigned.empty() ? 1.0 : static_cast<double>(s.totals.size()) / static_cast<double>(assigned.size());

  Control control(s);
  auto task = [&](std::int64_t k) {
    const std::int64_t r = todo[static_cast<std::size_t>(k)];
    if (s.stop) throw Interrupted(r);  // not started: it starts afresh on resume
    StateArrays resume;
    bool resumed = false;
    {
      std::lock_guard lock(s.mutex);
      if (auto it = s.states.find(r); it != s.states.end()) {
        resume = std::move(it->second);
        s.states.erase(it);
        resumed = true;
      }
      s.active[r].progress.realisation = r;
    }
    try {
      RealisationOptions ro;
      ro.control = &control;
      ro.resume = resumed ? &resume : nullptr;
      ro.chunk_events = options.chunk_events;
      RealisationResult result = run_realisation(plan, r, ro);
      std::lock_guard lock(s.mutex);
      insert(s.results, result);
      s.totals[r] = result.totals;
      if (!result.snapshots.empty()) s.snapshots = std::move(result.snapshots);
      s.account(s.active[r], result.collisions_here, result.events_here);
      s.active.erase(r);
      s.states.erase(r);
      s.changed.notify_all();
    } catch (const Interrupted&) {
      std::lock_guard lock(s.mutex);
      s.active.erase(r);
      s.changed.notify_all();
      throw;
    } catch (...) {
      std::lock_guard lock(s.mutex);
      s.errors.emplace(r, std::current_exception());
      s.active.erase(r);
      s.stop = true;  // the others stop at their next chunk instead of running to the end
      s.changed.notify_all();
      throw;
    }
  };

  std::exception_ptr pool_error;
  bool pool_done = false;
  const std::int64_t threads = options.threads.value_or(config.ensemble.threads);
  std::thread pool([&] {
    try {
      stats::for_each_realisation(0, static_cast<std::int64_t>(todo.size()), threads, task);
    } catch (...) {
      pool_error = std::current_exception();
    }
    std::lock_guard lock(s.mutex);
    pool_done = true;
    s.changed.notify_all();
  });

  // Whatever happens below (a checkpoint that cannot be written, a progress callback that throws),
  // the pool is stopped and joined before the error leaves this function.
  struct JoinPool {
    Shared& s;
    std::thread& pool;
    ~JoinPool() {
      if (!pool.joinable()) return;
      s.stop = true;
      pool.join();
    }
  } join_pool{s, pool};

  // Supervision: interrupts, periodic checkpoints, progress.
  const double interval = options.checkpoints ? config.checkpoint.interval : 0.0;
  auto next_checkpoint = after(start, interval);
  auto next_progress = after(start, options.progress_interval_s);
  std::uint64_t gathering = 0;  // generation of the periodic checkpoint being gathered, 0: none
  bool written_since_report = false;
  std::uint64_t collisions_at_report = 0;
  auto last_report = start;
  for (;;) {
    std::unique_lock lock(s.mutex);
    s.changed.wait_for(lock, std::chrono::milliseconds(50));
    if (pool_done) break;
    if (options.interrupt != nullptr && options.interrupt->load()) s.stop = true;
    const auto now = SteadyClock::now();
    if (interval > 0.0 && gathering == 0 && !s.stop && now >= next_checkpoint) gathering = ++s.generation;
    if (gathering != 0 && !s.stop && std::all_of(s.active.begin(), s.active.end(), [&](const auto& a) {
          return a.second.generation >= gathering;
        })) {
      RunCheckpoint c = finished_checkpoint(config, options, assigned, s.results, s.totals, s.snapshots);
      c.in_flight = s.states;
      // Deposits of running realisations are not needed again; states still to resume from are.
      for (const auto& [r, a] : s.active) s.states.erase(r);
      lock.unlock();
      write_checkpoint(checkpoint_path, c);
      lock.lock();
      gathering = 0;
      written_since_report = true;
      next_checkpoint = after(SteadyClock::now(), interval);
    }
    if (options.progress && now >= next_progress) {
      EnsembleProgress p;
      p.wall_s = seconds(now - start);
      p.realisations = static_cast<std::int64_t>(assigned.size());
      p.finished = static_cast<std::int64_t>(s.totals.size());
      double done = static_cast<double>(s.totals.size());
      for (const auto& [r, a] : s.active) {
        p.running.push_back(a.progress);
        done += a.progress.fraction;
      }
      p.collisions = s.collisions;
      const double dt = seconds(now - last_report);
      p.collisions_per_s = dt > 0.0 ? static_cast<double>(s.collisions - collisions_at_report) / dt : 0.0;
      p.fraction = assigned.empty() ? 1.0 : done / static_cast<double>(assigned.size());
      if (p.fraction > fraction_at_start) p.eta_s = p.wall_s * (1.0 - p.fraction) / (p.fraction - fraction_at_start);
      p.checkpoint_written = written_since_report;
      written_since_report = false;
      collisions_at_report = s.collisions;
      last_report = now;
      lock.unlock();
      options.progress(p);
      next_progress = after(now, options.progress_interval_s);
    }
  }
  pool.join();

  if (!s.errors.empty()) std::rethrow_exception(s.errors.begin()->second);
  EnsembleRun run;
  if (pool_error) {
    try {
      std::rethrow_exception(pool_error);
    } catch (const Interrupted&) {
      run.interrupted = true;
    }
  }
  run.results = std::move(s.results);
  run.snapshots = std::move(s.snapshots);
  run.totals = std::move(s.totals);
  run.collisions = s.collisions;
  run.events = s.events;
  if (run.interrupted && options.checkpoints) {
    RunCheckpoint c = checkpoint_of(config, run, options, assigned);
    c.in_flight = std::move(s.states);
    write_checkpoint(checkpoint_path, c);
    run.checkpoint = checkpoint_path;
  }
  run.wall_s = seconds(SteadyClock::now() - start);
  return run;
}

}  // namespace haff::md::run
