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
  if (options.output_path) c.output = *options.output_path;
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
  Control(Shared& s, const RunOptions& options) : s_(s), options_(options) {}
  Request poll(const RealisationProgress& p) override {
    if (options_.between_chunks) options_.between_chunks(p);
    std::lock_guard lock(s_.mutex);
    auto& a = s_.active[p.realisation];
    s_.account(a, p.collisions_here, p.events_here);
    a.progress = p;
    // The flag is seen here as well as by the supervisor: a realisation stops at the first chunk
    // after the signal, in the phase it was in.
    if (options_.interrupt != nullptr && options_.interrupt->load()) s_.stop = true;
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
  const RunOptions& options_;
};

// One call of run_ensemble: the realisations still to do run as tasks on a thread pool while the
// calling thread supervises (interrupts, periodic checkpoints, progress reports).
class EnsembleRunner {
 public:
  EnsembleRunner(const config::RunConfig& given, const RunOptions& options)
      : start_(SteadyClock::now()),
        options_(options),
        config_(options.resume ? options.resume->config : given),
        plan_((check_available(config_), make_plan(config_))),
        assigned_(options.resume ? options.resume->assigned : options.realisations.value_or(realisations_of(config_))),
        checkpoint_path_(options.checkpoint_path.value_or(
            std::filesystem::path(config_.checkpoint.path.value_or("haff.checkpoint")))),
        control_(s_, options) {
    s_.interrupt_after_events = options.interrupt_after_events;
    if (options.resume) {
      s_.results = options.resume->finished;
      s_.totals = options.resume->totals;
      s_.snapshots = options.resume->snapshots;
      s_.states = options.resume->in_flight;
    } else {
      s_.results = plan_.layout;
    }
    for (std::int64_t r : assigned_)
      if (!s_.totals.count(r)) todo_.push_back(r);
    fraction_at_start_ =
        assigned_.empty() ? 1.0 : static_cast<double>(s_.totals.size()) / static_cast<double>(assigned_.size());
  }

  EnsembleRun run() {
    std::thread pool([this] { run_pool(); });
    // Whatever happens below (a checkpoint that cannot be written, a progress callback that
    // throws), the pool is stopped and joined before the error leaves this function.
    struct JoinPool {
      Shared& s;
      std::thread& pool;
      ~JoinPool() {
        if (!pool.joinable()) return;
        s.stop = true;
        pool.join();
      }
    } join_pool{s_, pool};
    supervise();
    pool.join();
    return finish();
  }

 private:
  // The pool's thread: every realisation still to do, then the supervisor is told.
  void run_pool() {
    const std::int64_t threads = options_.threads.value_or(config_.ensemble.threads);
    try {
      stats::for_each_realisation(0, static_cast<std::int64_t>(todo_.size()), threads,
                                  [this](std::int64_t k) { run_one(todo_[static_cast<std::size_t>(k)]); });
    } catch (...) {
      pool_error_ = std::current_exception();
    }
    std::lock_guard lock(s_.mutex);
    pool_done_ = true;
    s_.changed.notify_all();
  }

  // One realisation, from its saved state if there is one.
  void run_one(std::int64_t r) {
    if (s_.stop) throw Interrupted(r);  // not started: it starts afresh on resume
    StateArrays resume;
    bool resumed = false;
    {
      std::lock_guard lock(s_.mutex);
      if (auto it = s_.states.find(r); it != s_.states.end()) {
        resume = std::move(it->second);
        s_.states.erase(it);
        resumed = true;
      }
      s_.active[r].progress.realisation = r;
    }
    try {
      RealisationOptions ro;
      ro.control = &control_;
      ro.resume = resumed ? &resume : nullptr;
      ro.chunk_events = options_.chunk_events;
      RealisationResult result = run_realisation(plan_, r, ro);
      std::lock_guard lock(s_.mutex);
      insert(s_.results, result);
      s_.totals[r] = result.totals;
      if (!result.snapshots.empty()) s_.snapshots = std::move(result.snapshots);
      s_.account(s_.active[r], result.collisions_here, result.events_here);
      s_.active.erase(r);
      s_.states.erase(r);
      s_.changed.notify_all();
    } catch (const Interrupted&) {
      std::lock_guard lock(s_.mutex);
      s_.active.erase(r);
      s_.changed.notify_all();
      throw;
    } catch (...) {
      std::lock_guard lock(s_.mutex);
      s_.errors.emplace(r, std::current_exception());
      s_.active.erase(r);
      s_.stop = true;  // the others stop at their next chunk instead of running to the end
      s_.changed.notify_all();
      throw;
    }
  }

  // The calling thread until the pool is done: interrupts, periodic checkpoints, progress.
  void supervise() {
    interval_ = options_.checkpoints ? config_.checkpoint.interval : 0.0;
    next_checkpoint_ = after(start_, interval_);
    next_progress_ = after(start_, options_.progress_interval_s);
    last_report_ = start_;
    for (;;) {
      std::unique_lock lock(s_.mutex);
      s_.changed.wait_for(lock, std::chrono::milliseconds(50));
      if (pool_done_) break;
      if (options_.interrupt != nullptr && options_.interrupt->load()) s_.stop = true;
      const auto now = SteadyClock::now();
      if (interval_ > 0.0 && gathering_ == 0 && !s_.stop && now >= next_checkpoint_) gathering_ = ++s_.generation;
      if (gathering_ != 0 && !s_.stop && all_deposited()) write_periodic_checkpoint(lock);
      if (options_.progress && now >= next_progress_) report_progress(lock, now);
    }
  }

  // Every running realisation has deposited its state for the checkpoint being gathered.
  bool all_deposited() const {
    return std::all_of(s_.active.begin(), s_.active.end(),
                       [&](const auto& a) { return a.second.generation >= gathering_; });
  }

  void write_periodic_checkpoint(std::unique_lock<std::mutex>& lock) {
    RunCheckpoint c = finished_checkpoint(config_, options_, assigned_, s_.results, s_.totals, s_.snapshots);
    c.in_flight = s_.states;
    // Deposits of running realisations are not needed again; states still to resume from are.
    for (const auto& [r, a] : s_.active) s_.states.erase(r);
    lock.unlock();
    write_checkpoint(checkpoint_path_, c);
    lock.lock();
    gathering_ = 0;
    written_since_report_ = true;
    next_checkpoint_ = after(SteadyClock::now(), interval_);
  }

  void report_progress(std::unique_lock<std::mutex>& lock, SteadyClock::time_point now) {
    EnsembleProgress p;
    p.wall_s = seconds(now - start_);
    p.realisations = static_cast<std::int64_t>(assigned_.size());
    p.finished = static_cast<std::int64_t>(s_.totals.size());
    double done = static_cast<double>(s_.totals.size());
    for (const auto& [r, a] : s_.active) {
      p.running.push_back(a.progress);
      done += a.progress.fraction;
    }
    p.collisions = s_.collisions;
    const double dt = seconds(now - last_report_);
    p.collisions_per_s = dt > 0.0 ? static_cast<double>(s_.collisions - collisions_at_report_) / dt : 0.0;
    p.fraction = assigned_.empty() ? 1.0 : done / static_cast<double>(assigned_.size());
    if (p.fraction > fraction_at_start_) p.eta_s = p.wall_s * (1.0 - p.fraction) / (p.fraction - fraction_at_start_);
    p.checkpoint_written = written_since_report_;
    written_since_report_ = false;
    collisions_at_report_ = s_.collisions;
    last_report_ = now;
    lock.unlock();
    options_.progress(p);
    next_progress_ = after(now, options_.progress_interval_s);
  }

  // The result once the pool has been joined: the first real error, or the records (and, when
  // interrupted, the checkpoint of everything not finished).
  EnsembleRun finish() {
    if (!s_.errors.empty()) std::rethrow_exception(s_.errors.begin()->second);
    EnsembleRun run;
    if (pool_error_) {
      try {
        std::rethrow_exception(pool_error_);
      } catch (const Interrupted&) {
        run.interrupted = true;
      }
    }
    run.results = std::move(s_.results);
    run.snapshots = std::move(s_.snapshots);
    run.totals = std::move(s_.totals);
    run.collisions = s_.collisions;
    run.events = s_.events;
    if (run.interrupted && options_.checkpoints) {
      RunCheckpoint c = checkpoint_of(config_, run, options_, assigned_);
      c.in_flight = std::move(s_.states);
      write_checkpoint(checkpoint_path_, c);
      run.checkpoint = checkpoint_path_;
    }
    run.wall_s = seconds(SteadyClock::now() - start_);
    return run;
  }

  const SteadyClock::time_point start_;
  const RunOptions& options_;
  const config::RunConfig& config_;
  const RunPlan plan_;
  const std::vector<std::int64_t> assigned_;
  const std::filesystem::path checkpoint_path_;
  Shared s_;
  Control control_;
  std::vector<std::int64_t> todo_;  // the assigned realisations not finished yet
  double fraction_at_start_ = 1.0;

  // The pool's outcome, written by the pool's thread (pool_done_ under s_.mutex).
  std::exception_ptr pool_error_;
  bool pool_done_ = false;

  // Supervision state, calling thread only.
  double interval_ = 0.0;
  SteadyClock::time_point next_checkpoint_, next_progress_, last_report_;
  std::uint64_t gathering_ = 0;  // generation of the periodic checkpoint being gathered, 0: none
  bool written_since_report_ = false;
  std::uint64_t collisions_at_report_ = 0;
};

}  // namespace

EnsembleRun run_ensemble(const config::RunConfig& config, const RunOptions& options) {
  return EnsembleRunner(config, options).run();
}

}  // namespace haff::md::run
