#include "md/run/job.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "md/io/checkpoint.hpp"
#include "md/io/h5.hpp"
#include "md/run/checkpoint.hpp"

namespace haff::md::run {

std::string duration_text(double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) return "?";
  const auto total = static_cast<long long>(std::llround(s));
  if (total < 60) return fmt::format("{}s", total);
  if (total < 3600) return fmt::format("{}m {:02}s", total / 60, total % 60);
  return fmt::format("{}h {:02}m", total / 3600, (total % 3600) / 60);
}

std::string progress_text(const config::RunConfig& c, const EnsembleProgress& p) {
  std::string where;
  if (!p.running.empty()) {
    const auto& r = p.running.front();
    const bool eq = r.phase == Phase::equilibration;
    std::string clock;
    if (eq)
      clock = fmt::format("tau {:.4g}/{:.4g}", r.tau, c.equilibration.tau);
    else if (c.production.tau_max)
      clock = fmt::format("tau {:.4g}/{:.4g}", r.tau, *c.production.tau_max);
    else if (c.production.t_max)
      clock = fmt::format("t {:.4g}/{:.4g}", r.time, *c.production.t_max);
    else
      clock = fmt::format("tau {:.4g}", r.tau);
    where = fmt::format("{} realisation {}{}  {}  T {:.4g}  ", name(r.phase), r.realisation,
                        p.running.size() > 1 ? fmt::format(" (+{} running)", p.running.size() - 1) : "", clock,
                        r.temperature);
  }
  return fmt::format("{}{}/{} done  {:.3g} collisions/s  {:.0f}%  ETA {}{}", where, p.finished, p.realisations,
                     p.collisions_per_s, 100.0 * p.fraction, duration_text(p.eta_s),
                     p.checkpoint_written ? "  (checkpoint written)" : "");
}

RunPaths fresh_run_paths(const config::RunConfig& config, std::int64_t rank, std::int64_t ranks) {
  RunPaths p;
  p.output = config.output.path;
  p.checkpoint_base = config.checkpoint.path.value_or(config.output.path + ".checkpoint");
  p.checkpoint = checkpoint_path_for_rank(p.checkpoint_base, rank, ranks);
  return p;
}

RunPaths resumed_run_paths(const RunCheckpoint& checkpoint, const std::filesystem::path& given, std::int64_t rank,
                           std::int64_t ranks) {
  RunPaths p;
  p.output = resumed_output_path(checkpoint, given);
  p.checkpoint_base = given;
  p.checkpoint = checkpoint_path_for_rank(given, rank, ranks);
  return p;
}

RunFiles::RunFiles(const RunPaths& paths, bool with_output, bool force, bool resuming) {
  if (with_output) {
    io::check_file_path(paths.output, "output.path");
    output_lock_.emplace(paths.output, "output.path");
    io::remove_stray_partials(paths.output);
  }
  io::check_file_path(paths.checkpoint, "checkpoint.path");
  checkpoint_lock_.emplace(paths.checkpoint, "checkpoint.path");
  io::remove_stray_partials(paths.checkpoint);
  if (with_output && std::filesystem::exists(paths.output) && !force)
    throw RunFileExists(fmt::format("output.path {} exists: pass --force to replace it, or choose another file with -o",
                                    paths.output.string()));
  if (resuming || !std::filesystem::exists(paths.checkpoint)) return;
  // The run replaces its checkpoint and removes it at the end: only a haff checkpoint may be there.
  const auto kind = io::file_kind(paths.checkpoint);
  if (kind != io::FileKind::checkpoint)
    throw io::Error(fmt::format(
        "checkpoint.path {} exists and is {}: a run replaces its checkpoint and removes it at the end, so haff "
        "leaves any other file alone, even with --force; choose another checkpoint.path (--set "
        "checkpoint.path=\"...\") or move the file",
        paths.checkpoint.string(), io::describe(kind)));
  if (!force)
    throw RunFileExists(fmt::format(
        "checkpoint.path {} exists, left by an interrupted run: continue it with `haff run --resume {}`, or pass "
        "--force to start afresh (it is then replaced)",
        paths.checkpoint.string(), paths.checkpoint_base.string()));
}

std::string keep_finished_work(const config::RunConfig& config, const EnsembleRun& run, const RunOptions& options,
                               const std::vector<std::int64_t>& assigned,
                               const std::filesystem::path& checkpoint_file) {
  try {
    write_checkpoint(checkpoint_file, checkpoint_of(config, run, options, assigned));
    return fmt::format(
        "the finished realisations are kept in the checkpoint {}; once the output can be written, continue with: "
        "haff run --resume {}",
        checkpoint_file.string(), checkpoint_file.string());
  } catch (const std::exception& e) {
    std::error_code ec;
    const bool previous = std::filesystem::exists(checkpoint_file, ec);
    return fmt::format("the checkpoint could not be written either: {}{}", e.what(),
                       previous ? fmt::format("; the previous checkpoint {} is kept: free space and continue with: "
                                              "haff run --resume {}",
                                              checkpoint_file.string(), checkpoint_file.string())
                                : std::string());
  }
}

std::vector<std::string> unreached_sample_points(const config::RunConfig& c, const EnsembleRun& run) {
  std::vector<std::string> out;
  if (run.totals.empty()) return out;
  // Where the earliest realisation ended, on both clocks.
  double tau = run.totals.begin()->second.tau, time = run.totals.begin()->second.time;
  std::int64_t tau_at = run.totals.begin()->first, time_at = tau_at;
  for (const auto& [r, t] : run.totals) {
    if (t.tau < tau) std::tie(tau, tau_at) = std::pair{t.tau, r};
    if (t.time < time) std::tie(time, time_at) = std::pair{t.time, r};
  }
  const auto& p = c.production;
  const std::string ends =
      fmt::format("{}{}{}", p.tau_max ? fmt::format("production.tau_max = {}", *p.tau_max) : "",
                  p.t_max ? fmt::format("{}production.t_max = {}", p.tau_max ? ", " : "", *p.t_max) : "",
                  p.collisions_max ? fmt::format(", production.collisions_max = {}", *p.collisions_max) : "");
  auto check = [&](const std::string& key, const std::vector<double>& points, config::Clock clock) {
    if (points.empty()) return;
    const bool in_tau = clock == config::Clock::tau;
    const double end = in_tau ? tau : time;
    const auto past = std::count_if(points.begin(), points.end(), [&](double x) { return x > end; });
    if (past == 0) return;
    const bool one = past == 1;
    const std::string consequence = key == "output.snapshots"
                                        ? (one ? "no snapshot is stored for it" : "no snapshots are stored for them")
                                        : (one ? "it holds NaN with count 0" : "they hold NaN with count 0");
    out.push_back(
        fmt::format("{} point{} of {} (up to {}) lie{} past the end of realisation {}, which ended at {} = "
                    "{:.6g} ({}): not sampled, {}",
                    past, one ? "" : "s", key, points.back(), one ? "s" : "", in_tau ? tau_at : time_at,
                    in_tau ? "tau" : "t", end, ends, consequence));
  };
  const auto& s = c.sampling;
  check("sampling.tau", s.tau.expand(), config::Clock::tau);
  check("sampling.t", s.t.expand(), config::Clock::time);
  check("sampling.histogram.tau", s.histogram.tau, config::Clock::tau);
  check("sampling.structure.tau", s.structure.tau, config::Clock::tau);
  if (!s.two_time.empty()) check("sampling.tau_w", s.tau_w, s.clock);
  check("output.snapshots", c.output.snapshots, config::Clock::tau);
  return out;
}

nlohmann::json run_summary(const EnsembleRun& run, const RunSummaryInputs& in) {
  std::uint64_t collisions = 0, events = 0, production = 0;
  for (const auto& [r, t] : run.totals) {
    collisions += t.collisions;
    events += t.events;
    production += t.production_collisions;
  }
  const auto& last = run.totals.rbegin()->second;
  nlohmann::json j;
  j["collisions"] = collisions;
  j["events"] = events;
  j["production_collisions"] = production;
  j["tau"] = last.tau;
  j["time"] = last.time;
  j["T"] = last.temperature;
  j["wall_s"] = in.wall_s;
  j["collisions_per_s"] = static_cast<double>(in.collisions_here) / in.wall_s;
  j["peak_rss_bytes"] = in.peak_rss_bytes;
  j["realisations"] = run.totals.size();
  j["last_realisation"] = run.totals.rbegin()->first;
  j["threads"] = in.threads;
  j["ranks"] = in.ranks;
  j["resumed"] = in.resumed;
  j["output"] = in.output.string();
  return j;
}

}  // namespace haff::md::run
