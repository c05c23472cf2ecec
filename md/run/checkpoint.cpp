#include "md/run/checkpoint.hpp"

#include <sstream>

#include <fmt/format.h>

#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/io/checkpoint.hpp"
#include "md/io/h5.hpp"
#include "md/run/plan.hpp"
#include "md/run/state_check.hpp"

namespace haff::md::run {

namespace {

constexpr const char* kind = "haff run";

// StateArrays entries as arrays under `prefix`, with a manifest of their types and column counts.
void put_state(io::CheckpointWriter& w, const std::string& prefix, const StateArrays& state) {
  std::string manifest;
  for (const auto& e : state.entries()) {
    const char type = std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          w.put(prefix + "/state/" + e.name, std::span<const T>(v));
          return std::is_same_v<T, double> ? 'd' : std::is_same_v<T, std::int64_t> ? 'i' : 'u';
        },
        e.values);
    manifest += fmt::format("{}\t{}\t{}\n", e.name, type, e.columns);
  }
  w.set(prefix + "/manifest", std::string_view(manifest));
}

StateArrays get_state(const io::CheckpointReader& r, const std::string& prefix) {
  StateArrays s;
  std::istringstream in(r.text(prefix + "/manifest"));
  std::string line;
  while (std::getline(in, line)) {
    const auto a = line.find('\t'), b = line.rfind('\t');
    if (a == std::string::npos || b == a || b + 1 >= line.size())
      throw io::Error(fmt::format("checkpoint: malformed manifest line \"{}\" in {}", line, prefix));
    const std::string name = line.substr(0, a);
    const char type = line[a + 1];
    const auto columns = static_cast<std::size_t>(std::stoull(line.substr(b + 1)));
    const std::string at = prefix + "/state/" + name;
    if (type == 'd')
      s.put(name, r.doubles(at), columns);
    else if (type == 'i')
      s.put(name, r.int64s(at), columns);
    else
      s.put(name, r.uint64s(at), columns);
  }
  return s;
}

void put_totals(io::CheckpointWriter& w, const std::map<std::int64_t, RealisationTotals>& totals) {
  std::vector<std::int64_t> r;
  std::vector<std::uint64_t> u;
  std::vector<double> f;
  for (const auto& [k, t] : totals) {
    r.push_back(k);
    u.insert(u.end(), {t.collisions, t.events, t.production_collisions, t.production_events});
    f.insert(f.end(), {t.tau, t.time, t.temperature, t.wall_s});
  }
  w.put("finished/totals/realisation", std::span<const std::int64_t>(r));
  w.put("finished/totals/counts", std::span<const std::uint64_t>(u));
  w.put("finished/totals/values", std::span<const double>(f));
}

std::map<std::int64_t, RealisationTotals> get_totals(const io::CheckpointReader& r) {
  const auto k = r.int64s("finished/totals/realisation");
  const auto u = r.uint64s("finished/totals/counts");
  const auto f = r.doubles("finished/totals/values");
  if (u.size() != 4 * k.size() || f.size() != 4 * k.size()) throw io::Error("checkpoint: finished/totals are damaged");
  std::map<std::int64_t, RealisationTotals> out;
  for (std::size_t i = 0; i < k.size(); ++i)
    out[k[i]] = RealisationTotals{u[4 * i], u[4 * i + 1], u[4 * i + 2], u[4 * i + 3],
                                  f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]};
  return out;
}

stats::EnsembleTable matching(const io::CheckpointReader& r, const std::string& name,
                              const stats::EnsembleTable& layout) {
  auto t = r.table(name);
  if (t.shape() != layout.shape())
    throw io::Error(fmt::format("checkpoint: {} has shape {}, the configuration gives {}", name,
                                stats::shape_text(t.shape()), stats::shape_text(layout.shape())));
  return t;
}

}  // namespace

std::filesystem::path checkpoint_path_for_rank(const std::filesystem::path& base, std::int64_t rank,
                                               std::int64_t ranks) {
  if (ranks <= 1) return base;
  return std::filesystem::path(base.string() + fmt::format(".rank{}-of-{}", rank, ranks));
}

std::filesystem::path resumed_output_path(const RunCheckpoint& c, const std::filesystem::path& given) {
  const auto here = given.parent_path();
  if (!c.output_from_checkpoint.empty()) {
    const std::filesystem::path stored(c.output_from_checkpoint);
    return stored.is_absolute() ? stored : (here / stored).lexically_normal();
  }
  const std::filesystem::path output(c.config.output.path);
  const std::filesystem::path checkpoint(c.config.checkpoint.path.value_or(c.config.output.path + ".checkpoint"));
  if (output.is_absolute() || checkpoint.is_absolute()) return output;
  for (const auto& part : checkpoint.parent_path())
    if (part == "..") return output;
  const auto relative = output.lexically_normal().lexically_relative(checkpoint.parent_path().lexically_normal());
  return relative.empty() ? output : (here / relative).lexically_normal();
}

namespace {

// `output` relative to the directory of `checkpoint` (both as this process names them), or
// absolute when it was given so.
std::string output_from(const std::filesystem::path& checkpoint, const std::filesystem::path& output) {
  if (output.is_absolute()) return output.string();
  std::error_code ec;
  const auto out = std::filesystem::absolute(output, ec).lexically_normal();
  const auto dir = std::filesystem::absolute(checkpoint, ec).lexically_normal().parent_path();
  const auto relative = out.lexically_relative(dir);
  return relative.empty() ? out.string() : relative.string();
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& c) {
  io::CheckpointWriter w(path);
  w.set("kind", std::string_view(kind));
  w.set("output_from_checkpoint",
        std::string_view(output_from(path, c.output.empty() ? std::filesystem::path(c.config.output.path) : c.output)));
  w.set("config_toml", std::string_view(config::to_toml(c.config)));
  w.set("force", std::int64_t{c.force ? 1 : 0});
  w.set("rank", c.rank);
  w.set("ranks", c.ranks);
  w.put("assigned", std::span<const std::int64_t>(c.assigned));
  for (std::size_t k = 0; k < c.finished.observables.size(); ++k) {
    w.put(fmt::format("finished/observables/{}/values", k), c.finished.observables[k].values);
    w.put(fmt::format("finished/observables/{}/other_clock", k), c.finished.observables[k].other_clock);
  }
  for (std::size_t k = 0; k < c.finished.dynamics.size(); ++k)
    w.put(fmt::format("finished/dynamics/{}/values", k), c.finished.dynamics[k].values);
  put_totals(w, c.totals);
  w.set("snapshots/count", static_cast<std::int64_t>(c.snapshots.size()));
  for (std::size_t f = 0; f < c.snapshots.size(); ++f) {
    const auto& s = c.snapshots[f];
    const std::string p = fmt::format("snapshots/{}/", f);
    w.set(p + "step", s.step);
    w.put(p + "clock", std::span<const double>(std::vector<double>{s.time, s.tau}));
    w.put(p + "position", std::span<const double>(s.position));
    w.put(p + "velocity", std::span<const double>(s.velocity));
  }
  std::vector<std::int64_t> in_flight;
  for (const auto& [r, state] : c.in_flight) {
    in_flight.push_back(r);
    put_state(w, fmt::format("in_flight/{}", r), state);
  }
  w.put("in_flight/realisations", std::span<const std::int64_t>(in_flight));
  w.commit();
}

RunCheckpoint read_checkpoint(const std::filesystem::path& path) {
  const io::CheckpointReader r(path);
  if (!r.has_value("kind") || r.text("kind") != kind)
    throw io::Error(fmt::format("{} is a haff checkpoint but not of `haff run`", path.string()));
  RunCheckpoint c;
  c.written_by = r.written_by();
  try {
    c.config = config::from_toml(r.text("config_toml"), path.string() + ":config_toml");
  } catch (const config::ConfigError& e) {
    throw io::Error(fmt::format("the configuration stored in {} does not load: {}", path.string(), e.what()));
  }
  if (r.has_value("output_from_checkpoint")) c.output_from_checkpoint = r.text("output_from_checkpoint");
  c.force = r.int64("force") != 0;
  c.rank = r.int64("rank");
  c.ranks = r.int64("ranks");
  c.assigned = r.int64s("assigned");
  c.finished = make_plan(c.config).layout;
  for (std::size_t k = 0; k < c.finished.observables.size(); ++k) {
    auto& s = c.finished.observables[k];
    s.values = matching(r, fmt::format("finished/observables/{}/values", k), s.values);
    s.other_clock = matching(r, fmt::format("finished/observables/{}/other_clock", k), s.other_clock);
  }
  for (std::size_t k = 0; k < c.finished.dynamics.size(); ++k) {
    auto& s = c.finished.dynamics[k];
    s.values = matching(r, fmt::format("finished/dynamics/{}/values", k), s.values);
  }
  c.totals = get_totals(r);
  const auto frames = r.int64("snapshots/count");
  for (std::int64_t f = 0; f < frames; ++f) {
    const std::string p = fmt::format("snapshots/{}/", f);
    const auto clock = r.doubles(p + "clock");
    if (clock.size() != 2) throw io::Error("checkpoint: a snapshot's clock is damaged");
    c.snapshots.push_back(
        Snapshot{r.int64(p + "step"), clock[0], clock[1], r.doubles(p + "position"), r.doubles(p + "velocity")});
  }
  for (std::int64_t k : r.int64s("in_flight/realisations"))
    c.in_flight.emplace(k, get_state(r, fmt::format("in_flight/{}", k)));
  // Damage the checksums cannot see (values rewritten by another program): nothing unphysical
  // may be continued.
  try {
    for (std::size_t f = 0; f < c.snapshots.size(); ++f) check_snapshot(c.config, f, c.snapshots[f]);
    for (const auto& [k, state] : c.in_flight) check_resumed_state(c.config, k, state);
  } catch (const std::runtime_error& e) {
    throw io::Error(fmt::format("{}: {}", path.string(), e.what()));
  }
  return c;
}

}  // namespace haff::md::run
