#include "md/io/h5md.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include <fmt/format.h>

#include "haff/version.hpp"
#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/io/h5md_units.hpp"
#include "md/io/snapshot_file.hpp"

namespace haff::md::io {

namespace {

// The shape [front..., back...], and the same as HDF5 dimensions.
std::vector<std::size_t> shape_of(std::initializer_list<std::size_t> front, const std::vector<std::size_t>& back) {
  std::vector<std::size_t> out(front);
  out.insert(out.end(), back.begin(), back.end());
  return out;
}
std::vector<hsize_t> dims(std::initializer_list<std::size_t> front, const std::vector<std::size_t>& back) {
  const auto s = shape_of(front, back);
  return {s.begin(), s.end()};
}

// The resolved configuration as attributes: /parameters/config/<section>/<key>.
void write_config_groups(const h5::Group& parameters, const config::RunConfig& c) {
  const auto root = parameters.create_group("config");
  for (const auto& [spec, value] : config::effective_values(c)) {
    std::string section = spec->section();
    std::replace(section.begin(), section.end(), '.', '/');  // sampling.tau -> sampling/tau
    const auto g = root.require_group(section);
    const std::string key = spec->leaf();
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>)
            g.set_bool_attribute(key, v);
          else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, double>)
            g.set_attribute(key, v);
          else if constexpr (std::is_same_v<T, std::string>)
            g.set_attribute(key, std::string_view(v));
          else if constexpr (std::is_same_v<T, std::vector<double>>)
            g.set_attribute(key, std::span<const double>(v));
          else
            g.set_attribute(key, v);
        },
        value);
  }
}

// Datasets a series group holds besides its constants.
const std::set<std::string>& series_datasets() {
  static const std::set<std::string> names{"step",
                                           "time",
                                           "tau",
                                           "value",
                                           "error",
                                           "count",
                                           "realisation",
                                           "value_per_realisation",
                                           "time_per_realisation",
                                           "tau_per_realisation",
                                           "waiting_time",
                                           "lag_time"};
  return names;
}

void write_summary(const h5::Group& g, const stats::EnsembleTable& table, const std::vector<hsize_t>& shape,
                   bool per_realisation) {
  const auto s = table.summarise();
  g.write<double>("value", s.mean, shape);
  g.write<double>("error", s.error, shape);
  g.write<std::int64_t>("count", s.count, shape);
  if (per_realisation) {
    const auto r = table.realisations();
    auto rows = shape;
    rows.insert(rows.begin(), r.size());
    g.write<double>("value_per_realisation", table.values(), rows);
    g.write("realisation", r);
  }
}

void write_attributes(const h5::Group& g, const std::vector<std::pair<std::string, std::string>>& attributes) {
  for (const auto& [k, v] : attributes) g.set_attribute(k, std::string_view(v));
}

// /particles/all: the snapshots of one realisation, as H5MD's particle group.
struct SnapshotGroup {
  h5::Dataset step, time, tau, position, velocity, edges;

  // Creates `path` with its box, the series empty, each chunked for the `frames` the run records.
  // Step and time are written once, under position, and linked from velocity and box/edges
  // (H5MD shares them by hard links). Positions and velocities are compressed.
  static SnapshotGroup create(const h5::Group& root, const std::string& path, std::int64_t realisation, std::size_t N,
                              std::size_t d, std::size_t frames) {
    SnapshotGroup s;
    const auto group = root.create_group(path);
    group.set_attribute("realisation", realisation);
    const auto box = group.create_group("box");
    box.set_attribute("dimension", static_cast<std::int64_t>(d));
    box.set_attribute("boundary", std::vector<std::string>(d, "periodic"));
    const auto pos = group.create_group("position");
    const auto F = static_cast<hsize_t>(std::max<std::size_t>(1, frames));
    s.step = pos.create_series<std::int64_t>("step", {}, F);
    s.time = pos.create_series<double>("time", {}, F);
    s.tau = pos.create_series<double>("tau", {}, F);
    s.position = pos.create_series<double>("value", {N, d}, F, true);
    const auto vel = group.create_group("velocity");
    s.velocity = vel.create_series<double>("value", {N, d}, F, true);
    for (const char* name : {"step", "time", "tau"}) {
      group.hard_link(std::string("position/") + name, std::string("velocity/") + name);
      if (std::string(name) != "tau")
        group.hard_link(std::string("position/") + name, std::string("box/edges/") + name);
    }
    s.edges = group.create_series<double>("box/edges/value", {d}, F);
    s.time.set_attribute("unit", units::time);
    s.position.set_attribute("unit", units::length);
    s.velocity.set_attribute("unit", units::velocity);
    s.edges.set_attribute("unit", units::length);
    return s;
  }

  void append(std::int64_t step_, double time_, double tau_, std::span<const double> position_,
              std::span<const double> velocity_, const std::vector<double>& box_edges) const {
    step.append<std::int64_t>(std::span<const std::int64_t>(&step_, 1));
    time.append<double>(std::span<const double>(&time_, 1));
    tau.append<double>(std::span<const double>(&tau_, 1));
    position.append<double>(position_);
    velocity.append<double>(velocity_);
    edges.append<double>(box_edges);
  }
};

}  // namespace

struct H5mdWriter::Snapshots {
  SnapshotGroup all;
};

H5mdWriter::H5mdWriter(const config::RunConfig& config, Provenance provenance, bool force)
    : H5mdWriter(config, std::move(provenance),
                 force ? AtomicOutput::IfExists::replace : AtomicOutput::IfExists::refuse) {}

H5mdWriter::H5mdWriter(const config::RunConfig& config, Provenance provenance, AtomicOutput::IfExists if_exists)
    : H5mdWriter(config, std::move(provenance), if_exists, config.output.path) {}

H5mdWriter::H5mdWriter(const config::RunConfig& config, Provenance provenance, AtomicOutput::IfExists if_exists,
                       const std::filesystem::path& destination)
    : config_(config),
      provenance_(std::move(provenance)),
      output_(std::make_unique<AtomicOutput>(destination, if_exists)),
      file_(h5::File::create(output_->temporary())) {
  const auto root = file_.root();
  const auto h5md = root.create_group("h5md");
  h5md.set_attribute("version", std::span<const std::int64_t>(std::vector<std::int64_t>{1, 1}));
  std::string author = config.output.author;
  if (author.empty()) author = provenance_.user.empty() ? "unknown" : provenance_.user;
  h5md.create_group("author").set_attribute("name", std::string_view(author));
  const auto creator = h5md.create_group("creator");
  creator.set_attribute("name", "haff");
  creator.set_attribute("version", haff::version);
  const auto unit_module = h5md.create_group("modules/units");
  unit_module.set_attribute("version", std::span<const std::int64_t>(std::vector<std::int64_t>{1, 0}));
  unit_module.set_attribute("system", units::system);

  const auto parameters = root.create_group("parameters");
  parameters.write_string("config_toml", config::to_toml(config_));
  write_config_groups(parameters, config_);
}

H5mdWriter::~H5mdWriter() = default;

void H5mdWriter::append_snapshot(std::int64_t step, double time, double tau, std::span<const double> position,
                                 std::span<const double> velocity) {
  const auto N = static_cast<std::size_t>(config_.system.N);
  const auto d = static_cast<std::size_t>(config_.system.d);
  if (position.size() != N * d || velocity.size() != N * d)
    throw Error(fmt::format("a snapshot needs N d = {} positions and velocities, got {} and {}", N * d, position.size(),
                            velocity.size()));
  if (!snapshots_) {
    const auto root = file_.root();
    if (root.exists("particles")) throw Error("particles/all was already copied into " + path().string());
    snapshots_ = std::make_unique<Snapshots>();
    snapshots_->all =
        SnapshotGroup::create(root, "particles/all", config_.ensemble.first, N, d, config_.output.snapshots.size());
  }
  snapshots_->all.append(step, time, tau, position, velocity, config_.system.box_edges());
}

void H5mdWriter::copy_particles_from(const std::filesystem::path& other) {
  if (snapshots_) throw Error("cannot copy particles into " + path().string() + ": it has snapshots already");
  {
    const auto source = h5::File::open(other);
    if (!source.root().is_group("particles/all")) return;
  }
  // Read and written again rather than copied, so that the merged file has this writer's layout
  // (chunks, compression) whatever wrote the input: the values are the same bits.
  const auto s = read_snapshots(other);
  for (std::size_t f = 0; f < s.frames(); ++f)
    append_snapshot(s.step[f], s.time[f], s.tau[f], s.position_of(f), s.velocity_of(f));
}

void H5mdWriter::write_results(const EnsembleResults& results) {
  if (results_written_) throw Error("the results of " + path().string() + " were already written");
  results_written_ = true;
  const bool per_realisation = config_.output.per_realisation;
  const double half_N = 0.5 * static_cast<double>(config_.system.N);
  const auto root = file_.root();
  for (const auto& s : results.observables) {
    const auto g = root.create_group("observables/" + s.name);
    const std::size_t n = s.grid.size();
    if (s.values.shape() != shape_of({n}, s.value_shape) || s.other_clock.shape() != std::vector<std::size_t>{n})
      throw Error(fmt::format("observable {}: tables do not match its grid of {} points", s.name, n));
    g.set_attribute("clock", config::name(s.clock));
    const auto other = s.other_clock.summarise().mean;
    if (s.clock == Clock::tau) {
      if (s.step.size() != n)
        throw Error(fmt::format("observable {}: {} steps for {} samples", s.name, s.step.size(), n));
      g.write("step", s.step);
      g.write("time", other).set_attribute("unit", units::time);
      g.write("tau", s.grid);
    } else {
      // In the t clock the collision count differs between realisations: step is the ensemble
      // mean rounded (H5MD wants integers), -1 where no realisation reached the sample.
      std::vector<std::int64_t> step(n);
      for (std::size_t i = 0; i < n; ++i) step[i] = std::isnan(other[i]) ? -1 : std::llround(other[i] * half_N);
      g.write("step", step);
      g.write("time", s.grid).set_attribute("unit", units::time);
      g.write("tau", other);
    }
    write_summary(g, s.values, dims({n}, s.value_shape), per_realisation);
    if (per_realisation)
      g.write<double>(s.clock == Clock::tau ? "time_per_realisation" : "tau_per_realisation", s.other_clock.values(),
                      {s.other_clock.size(), n});
    for (const auto& [name, values] : s.constants) g.write(name, values);
    write_attributes(g, s.attributes);
  }
  for (const auto& s : results.dynamics) {
    const auto g = root.create_group("dynamics/all/" + s.name);
    if (s.values.shape() != shape_of({s.waiting.size(), s.lag.size()}, s.value_shape))
      throw Error(fmt::format("two-time function {}: table does not match its {} waiting times and {} lags", s.name,
                              s.waiting.size(), s.lag.size()));
    g.set_attribute("clock", config::name(s.clock));
    g.write("waiting_time", s.waiting);
    g.write("lag_time", s.lag);
    write_summary(g, s.values, dims({s.waiting.size(), s.lag.size()}, s.value_shape), per_realisation);
    write_attributes(g, s.attributes);
  }
}

void H5mdWriter::commit(double wall_time_s) {
  provenance_.wall_time_s = wall_time_s;
  write_provenance(file_.root().create_group("parameters/provenance"), provenance_);
  snapshots_.reset();
  file_.close();
  output_->commit();
}

// ---- reading -------------------------------------------------------------------------------------

namespace {

Clock clock_of(const h5::Group& g) {
  const std::string c = g.string_attribute("clock");
  if (c == "tau") return Clock::tau;
  if (c == "t") return Clock::time;
  throw Error(fmt::format("{} has clock \"{}\", not tau or t", g.describe(), c));
}

std::vector<std::size_t> tail_shape(const h5::Dataset& ds, std::size_t skip) {
  const auto shape = ds.shape();
  return {shape.begin() + static_cast<std::ptrdiff_t>(std::min(skip, shape.size())), shape.end()};
}

stats::EnsembleTable read_table(const h5::Group& g, const std::string& dataset, std::vector<std::size_t> shape) {
  if (!g.is_dataset(dataset) || !g.is_dataset("realisation"))
    throw Error(
        fmt::format("{} has no per-realisation records ({}): it was written with output.per_realisation = "
                    "false, and cannot be merged exactly",
                    g.describe(), dataset));
  try {
    return stats::EnsembleTable::from_rows(std::move(shape), g.open_dataset("realisation").read<std::int64_t>(),
                                           g.open_dataset(dataset).read<double>());
  } catch (const std::invalid_argument& e) {
    // The records do not match the grid and realisations stored beside them: say where.
    throw Error(fmt::format("{}/{} is malformed: {}", g.describe(), dataset, e.what()));
  }
}

std::vector<std::pair<std::string, std::string>> read_attributes(const h5::Group& g) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& name : g.attribute_names())
    if (name != "clock") out.emplace_back(name, g.string_attribute(name));
  return out;
}

void read_observables(const h5::Group& g, const std::string& prefix, EnsembleResults& out) {
  for (const auto& child : g.children()) {
    if (!g.is_group(child)) continue;
    const auto s = g.open_group(child);
    if (!s.is_dataset("value")) {
      read_observables(s, prefix + child + "/", out);
      continue;
    }
    OneTimeSeries series;
    series.name = prefix + child;
    series.clock = clock_of(s);
    const auto value = s.open_dataset("value");
    series.value_shape = tail_shape(value, 1);
    if (series.clock == Clock::tau) {
      series.grid = s.open_dataset("tau").read<double>();
      series.step = s.open_dataset("step").read<std::int64_t>();
    } else {
      series.grid = s.open_dataset("time").read<double>();
    }
    std::vector<std::size_t> shape{series.grid.size()};
    shape.insert(shape.end(), series.value_shape.begin(), series.value_shape.end());
    series.values = read_table(s, "value_per_realisation", shape);
    series.other_clock = read_table(s, series.clock == Clock::tau ? "time_per_realisation" : "tau_per_realisation",
                                    {series.grid.size()});
    for (const auto& name : s.children())
      if (s.is_dataset(name) && !series_datasets().count(name))
        series.constants.emplace_back(name, s.open_dataset(name).read<double>());
    series.attributes = read_attributes(s);
    out.observables.push_back(std::move(series));
  }
}

}  // namespace

StoredRun read_run(const std::filesystem::path& path) {
  StoredRun run;
  run.path = path;
  const auto file = h5::File::open(path);
  const auto root = file.root();
  if (!root.is_group("h5md") || !root.is_dataset("parameters/config_toml") || !root.is_group("parameters/provenance"))
    throw Error(
        fmt::format("{} is not a complete haff output file (no /h5md, /parameters/config_toml or "
                    "/parameters/provenance)",
                    path.string()));
  run.config_toml = root.open_dataset("parameters/config_toml").read_string();
  try {
    run.config = config::from_toml(run.config_toml, path.string() + ":/parameters/config_toml");
  } catch (const config::ConfigError& e) {
    throw Error(fmt::format("the configuration stored in {} does not load: {}", path.string(), e.what()));
  }
  run.provenance = read_provenance(root.open_group("parameters/provenance"));
  run.has_particles = root.is_group("particles/all");
  if (root.is_group("observables")) read_observables(root.open_group("observables"), "", run.results);
  if (root.is_group("dynamics/all")) {
    const auto all = root.open_group("dynamics/all");
    for (const auto& child : all.children()) {
      const auto s = all.open_group(child);
      TwoTimeSeries series;
      series.name = child;
      series.clock = clock_of(s);
      series.waiting = s.open_dataset("waiting_time").read<double>();
      series.lag = s.open_dataset("lag_time").read<double>();
      series.value_shape = tail_shape(s.open_dataset("value"), 2);
      std::vector<std::size_t> shape{series.waiting.size(), series.lag.size()};
      shape.insert(shape.end(), series.value_shape.begin(), series.value_shape.end());
      series.values = read_table(s, "value_per_realisation", shape);
      series.attributes = read_attributes(s);
      run.results.dynamics.push_back(std::move(series));
    }
  }
  return run;
}

}  // namespace haff::md::io
