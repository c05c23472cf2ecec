#include "md/run/memory_estimate.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "md/observers/registry.hpp"
#include "md/run/plan.hpp"
#include "md/stats/parallel.hpp"

namespace haff::md::run {

namespace {

// Peak resident bytes per particle of one realisation's solver, measured with `haff run --json`
// (the slope of peak_rss_bytes between N = 2x10^5 and 8x10^5, one realisation, the stored
// velocities of one waiting time subtracted): the engine's arrays, cells and event calendar, and
// the initial placement's grid. EDMD 184 (3D) and 170 (2D), DSMC 40 bytes.
double solver_bytes_per_particle(const config::RunConfig& c) {
  if (c.system.solver == config::Solver::dsmc) {
    // A mixture adds each particle's one-byte species index (md/dsmc/simulation_mixture.hpp).
    const double species = c.system.has_species() ? 1.0 : 0.0;
    return (c.dsmc.track_positions ? 40.0 + 3.0 * 8.0 : 40.0) + species;
  }
  return c.system.d == 3 ? 185.0 : 170.0;
}

double grid_points(const config::GridConfig& g) {
  switch (g.spacing) {
    case config::GridSpacing::none:
      return 0.0;
    case config::GridSpacing::list:
      return static_cast<double>(g.values.size());
    case config::GridSpacing::linear:
    case config::GridSpacing::log:
      break;
  }
  return static_cast<double>(g.points) + (g.include_zero && g.start > 0.0 ? 1.0 : 0.0);
}

// Doubles in one sample of every series of an observable (histograms are sized from the
// configuration directly: their series() builds the bin edges).
double values_per_sample(const std::string& name, const config::RunConfig& c) {
  const ObservableEntry& entry = find_observable(name);
  double total = 0.0;
  for (const auto& spec : entry.series(recorder_options(c))) {
    double v = 1.0;
    for (std::size_t s : spec.value_shape) v *= static_cast<double>(s);
    total += v;
  }
  return total;
}

// How a grid's size is set: "sampling.lag.points = 50", or "sampling.lag (12 values)" for a list.
std::string grid_key(const std::string& key, const config::GridConfig& g) {
  switch (g.spacing) {
    case config::GridSpacing::none:
      return key + " (none)";
    case config::GridSpacing::list:
      return fmt::format("{} ({} values)", key, g.values.size());
    case config::GridSpacing::linear:
    case config::GridSpacing::log:
      break;
  }
  return fmt::format("{}.points = {}", key, g.points);
}

}  // namespace

std::string byte_text(double bytes) {
  static const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  double b = bytes;
  while (b >= 1000.0 && u < 4) {
    b /= 1000.0;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} B", b) : fmt::format("{:.3g} {}", b, units[u]);
}

std::string MemoryEstimate::parts_text() const {
  std::string list;
  for (const auto& p : parts) {
    if (p.bytes < 0.05 * bytes && !list.empty()) break;
    list += fmt::format("{}{} {} ({})", list.empty() ? "" : "; ", p.what, byte_text(p.bytes), p.keys);
  }
  return list;
}

std::string MemoryEstimate::text() const {
  const std::string list = parts_text();
  return fmt::format("about {}{}", byte_text(bytes), list.empty() ? "" : ": " + list);
}

MemoryEstimate estimate_memory(const config::RunConfig& c, std::int64_t realisations) {
  const auto& s = c.sampling;
  const double N = static_cast<double>(c.system.N);
  const double R = static_cast<double>(std::max<std::int64_t>(realisations, 0));
  const double threads = static_cast<double>(stats::thread_count(c.ensemble.threads));
  const double running = std::max(1.0, std::min(threads, R));
  const double d = static_cast<double>(c.system.d);
  const std::string N_key = fmt::format("system.N = {}", c.system.N);
  const std::string threads_key = fmt::format("ensemble.threads = {}", c.ensemble.threads);
  const std::string R_key = fmt::format("ensemble.realisations = {}", c.ensemble.realisations);

  MemoryEstimate e;
  auto add = [&](std::string what, std::string keys, double bytes) {
    if (bytes > 0.0) e.parts.push_back({std::move(what), std::move(keys), bytes});
  };

  // Particles: the solver's arrays, and a copy of them in a deposited checkpoint state.
  add("particles of the running realisations", N_key + ", " + threads_key,
      running * N * (solver_bytes_per_particle(c) + 2.0 * d * 8.0 + 16.0));

  // Two-time recorders: velocities (and for displacements positions) stored at each waiting time,
  // in the running realisations and their checkpoint copies; lag accumulators.
  const double W = static_cast<double>(s.tau_w.size());
  const double L = grid_points(s.lag);
  double two_time_values = 0.0, stored_per_particle = 0.0;
  if (W > 0.0 && L > 0.0)
    for (const auto& name : s.two_time) {
      two_time_values += values_per_sample(name, c);
      stored_per_particle += (name == "mean_square_displacement" ? 2.0 : 1.0) * d * 8.0;
    }
  add("values stored at the waiting times",
      fmt::format("{}, sampling.tau_w ({} waiting times), {}", N_key, s.tau_w.size(), threads_key),
      2.0 * running * W * N * stored_per_particle);

  // Records per realisation: one-time series on both grids (value and the other clock),
  // histograms, two-time functions. Each is held in the ensemble tables, in a checkpoint copy and
  // by the output writer.
  double one_time_values = 0.0;
  for (const auto& name : s.observables) one_time_values += values_per_sample(name, c) + 1.0;
  const double Ptau = grid_points(s.tau), Pt = grid_points(s.t);
  const double kinds = static_cast<double>(s.histogram.kinds.size());
  const double H = static_cast<double>(s.histogram.tau.size());
  const double bins = static_cast<double>(s.histogram.bins);
  const double copies = 3.0;
  add("one-time records",
      fmt::format("{}, {}, {}", grid_key("sampling.tau", s.tau), grid_key("sampling.t", s.t), R_key),
      copies * (R + running) * (Ptau + Pt) * one_time_values * 8.0);
  add("velocity histograms",
      fmt::format("sampling.histogram.bins = {}, sampling.histogram.tau ({} points), {}", s.histogram.bins,
                  s.histogram.tau.size(), R_key),
      copies * (R + running) * H * (kinds * bins + 1.0) * 8.0 + 2.0 * running * kinds * bins * 8.0);
  add("two-time records",
      fmt::format("{}, sampling.tau_w ({} waiting times), {}", grid_key("sampling.lag", s.lag), s.tau_w.size(), R_key),
      (copies * R + 4.0 * running) * W * L * two_time_values * 8.0);

  // Snapshots of the first realisation: positions and velocities, in the run, the checkpoint and
  // the output writer.
  add("particle snapshots", fmt::format("output.snapshots ({} frames), {}", c.output.snapshots.size(), N_key),
      copies * static_cast<double>(c.output.snapshots.size()) * N * 2.0 * d * 8.0);

  // The list of realisations and the sample grids (copied into each series and recorder).
  add("realisation bookkeeping", R_key, R * 64.0);
  add("sample grids",
      fmt::format("{}, {}, {}", grid_key("sampling.tau", s.tau), grid_key("sampling.t", s.t),
                  grid_key("sampling.lag", s.lag)),
      8.0 * (Ptau + Pt + L) * (4.0 + static_cast<double>(s.observables.size() + s.two_time.size())));

  std::sort(e.parts.begin(), e.parts.end(), [](const auto& a, const auto& b) { return a.bytes > b.bytes; });
  for (const auto& p : e.parts) e.bytes += p.bytes;
  return e;
}

namespace {

// A "Name:   123 kB" line of /proc/self/status, in bytes.
std::optional<double> status_bytes(const std::string& name) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(name + ":", 0) != 0) continue;
    std::istringstream in(line.substr(name.size() + 1));
    double kb = 0.0;
    if (in >> kb) return kb * 1024.0;
  }
  return std::nullopt;
}

void lower(std::optional<MemoryRoom>& room, double bytes, std::string source) {
  bytes = std::max(0.0, bytes);
  if (!room || bytes < room->bytes) room = MemoryRoom{bytes, std::move(source)};
}

// What a new thread adds to the address space before it allocates anything: its stack (the
// default pthread stack is RLIMIT_STACK's soft value) and its malloc arena (glibc reserves 64 MiB
// per arena on 64-bit systems).
double thread_reserve_bytes() {
  rlimit stack{};
  double bytes = 8.0 * 1024 * 1024;
  if (::getrlimit(RLIMIT_STACK, &stack) == 0 && stack.rlim_cur != RLIM_INFINITY)
    bytes = static_cast<double>(stack.rlim_cur);
  return bytes + 64.0 * 1024 * 1024;
}

}  // namespace

std::optional<MemoryRoom> memory_room(std::int64_t threads) {
  std::optional<MemoryRoom> room;
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream in(line.substr(13));
    double kb = 0.0;
    if (in >> kb) lower(room, kb * 1024.0, "available on this machine (MemAvailable in /proc/meminfo)");
    break;
  }
  // Under a cgroup v2 limit (containers, batch jobs) the room left there may be smaller.
  std::ifstream max_file("/sys/fs/cgroup/memory.max"), current_file("/sys/fs/cgroup/memory.current");
  std::string max_text;
  double current = 0.0;
  if (max_file >> max_text && max_text != "max" && current_file >> current) {
    try {
      lower(room, std::stod(max_text) - current, "left under this job's cgroup memory limit (memory.max)");
    } catch (const std::exception&) {
      // an unreadable limit is no limit
    }
  }
  // The process's own limits: past them an allocation fails (std::bad_alloc) whatever the machine has.
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double in_use = status_bytes("VmSize").value_or(0.0);
    const double reserve = static_cast<double>(std::max<std::int64_t>(threads, 1) + 1) * thread_reserve_bytes();
    lower(room, static_cast<double>(limit.rlim_cur) - in_use - reserve,
          fmt::format("left under this process's address-space limit (ulimit -v = {} kB, of which {} are in use and "
                      "{} are reserved for the stacks and allocator arenas of the run's threads)",
                      static_cast<unsigned long long>(limit.rlim_cur) / 1024, byte_text(in_use), byte_text(reserve)));
  }
  if (::getrlimit(RLIMIT_DATA, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double in_use = status_bytes("VmData").value_or(0.0);
    lower(room, static_cast<double>(limit.rlim_cur) - in_use,
          fmt::format("left under this process's data limit (ulimit -d = {} kB, of which {} are in use)",
                      static_cast<unsigned long long>(limit.rlim_cur) / 1024, byte_text(in_use)));
  }
  return room;
}

std::string does_not_fit_text(const MemoryEstimate& estimate, const MemoryRoom& room) {
  return fmt::format(
      "the run needs about {} of memory, more than the {} {}. Most of it: {}. Lower the keys named (or run fewer "
      "realisations at once: ensemble.threads, --realisations a:b)",
      byte_text(estimate.bytes), byte_text(room.bytes), room.source, estimate.parts_text());
}

}  // namespace haff::md::run
