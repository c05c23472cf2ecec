#include "python/bindings/result.hpp"

#include <cmath>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "md/config/serialise.hpp"
#include "md/io/h5.hpp"
#include "md/io/h5md.hpp"
#include "md/run/output.hpp"
#include "md/stats/parallel.hpp"
#include "python/bindings/bindings.hpp"
#include "python/bindings/config.hpp"

namespace py = pybind11;

namespace haff::python {

std::filesystem::path Result::write(const std::filesystem::path& file, bool force) const {
  if (!force && std::filesystem::exists(file))
    throw std::runtime_error(fmt::format("{} exists: pass force=True to replace it", file.string()));
  auto c = config;
  c.output.path = file.string();
  md::run::EnsembleRun run;
  run.results = results;
  run.snapshots = snapshots;
  run.totals = totals;
  auto record = md::io::Provenance::now(command_line);
  record.notes.emplace("threads", std::to_string(md::stats::thread_count(c.ensemble.threads)));
  record.notes.emplace("mpi_ranks", "1");
  record.notes.emplace("written_by", "the Python module haff (Result.write)");
  if (path) record.notes.emplace("read_from", path->string());
  return md::run::write_output(c, run, std::move(record), force, wall_s);
}

Result read_result(const std::filesystem::path& path) {
  auto stored = md::io::read_run(path);
  Result r;
  r.config = std::move(stored.config);
  r.results = std::move(stored.results);
  r.provenance = std::move(stored.provenance);
  r.path = path;
  r.wall_s = r.provenance->wall_time_s;
  r.command_line = r.provenance->command_line;
  if (stored.has_particles) {
    const auto file = md::io::h5::File::open(path);
    const auto all = file.root().open_group("particles/all");
    const auto step = all.open_dataset("position/step").read<std::int64_t>();
    const auto time = all.open_dataset("position/time").read<double>();
    const auto tau = all.open_dataset("position/tau").read<double>();
    const auto position = all.open_dataset("position/value").read<double>();
    const auto velocity = all.open_dataset("velocity/value").read<double>();
    const std::size_t frame = step.empty() ? 0 : position.size() / step.size();
    if (time.size() != step.size() || tau.size() != step.size() || velocity.size() != position.size() ||
        frame * step.size() != position.size())
      throw md::io::Error(fmt::format("{}: /particles/all has inconsistent snapshot datasets", path.string()));
    for (std::size_t f = 0; f < step.size(); ++f) {
      const auto first = static_cast<std::ptrdiff_t>(f * frame), last = static_cast<std::ptrdiff_t>((f + 1) * frame);
      r.snapshots.push_back(md::Snapshot{step[f], time[f], tau[f],
                                         std::vector<double>(position.begin() + first, position.begin() + last),
                                         std::vector<double>(velocity.begin() + first, velocity.begin() + last)});
    }
  }
  return r;
}

namespace {

template <class T>
py::array_t<T> array(const std::vector<T>& values, std::vector<py::ssize_t> shape) {
  py::ssize_t size = 1;
  for (auto s : shape) size *= s;
  if (size != static_cast<py::ssize_t>(values.size()))
    throw std::logic_error(fmt::format("{} values for an array of {} elements", values.size(), size));
  py::array_t<T> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

std::vector<py::ssize_t> dims(std::initializer_list<std::size_t> lead, const std::vector<std::size_t>& tail) {
  std::vector<py::ssize_t> out;
  for (auto x : lead) out.push_back(static_cast<py::ssize_t>(x));
  for (auto x : tail) out.push_back(static_cast<py::ssize_t>(x));
  return out;
}

// The datasets of one series group as the H5MD writer (md/io/h5md.cpp) lays them out: mean,
// error and count of the records, the per-realisation records and the realisation indices.
void add_summary(py::dict& g, const md::stats::EnsembleTable& table, std::vector<py::ssize_t> shape) {
  const auto s = table.summarise();
  g["value"] = array(s.mean, shape);
  g["error"] = array(s.error, shape);
  g["count"] = array(s.count, shape);
  const auto r = table.realisations();
  shape.insert(shape.begin(), static_cast<py::ssize_t>(r.size()));
  g["value_per_realisation"] = array(table.values(), shape);
  g["realisation"] = array(r, {static_cast<py::ssize_t>(r.size())});
}

py::dict attributes(const std::vector<std::pair<std::string, std::string>>& list, md::Clock clock) {
  py::dict a;
  a["clock"] = md::config::name(clock);
  for (const auto& [k, v] : list) a[py::str(k)] = v;
  return a;
}

// {"observables/temperature": {"datasets": {...}, "attributes": {...}}, "dynamics/all/...": ...,
// "particles/all": ...}: every group of the file with its datasets as numpy arrays.
py::dict groups(const Result& r) {
  py::dict out;
  const double half_N = 0.5 * static_cast<double>(r.config.system.N);
  for (const auto& s : r.results.observables) {
    py::dict g;
    const std::size_t n = s.grid.size();
    const auto other = s.other_clock.summarise().mean;
    if (s.clock == md::Clock::tau) {
      g["step"] = array(s.step, {static_cast<py::ssize_t>(s.step.size())});
      g["time"] = array(other, {static_cast<py::ssize_t>(n)});
      g["tau"] = array(s.grid, {static_cast<py::ssize_t>(n)});
    } else {
      // As the writer: the ensemble-mean collision count rounded, -1 where no realisation got there.
      std::vector<std::int64_t> step(n);
      for (std::size_t i = 0; i < n; ++i) step[i] = std::isnan(other[i]) ? -1 : std::llround(other[i] * half_N);
      g["step"] = array(step, {static_cast<py::ssize_t>(n)});
      g["time"] = array(s.grid, {static_cast<py::ssize_t>(n)});
      g["tau"] = array(other, {static_cast<py::ssize_t>(n)});
    }
    add_summary(g, s.values, dims({n}, s.value_shape));
    g[s.clock == md::Clock::tau ? "time_per_realisation" : "tau_per_realisation"] =
        array(s.other_clock.values(), {static_cast<py::ssize_t>(s.other_clock.size()), static_cast<py::ssize_t>(n)});
    for (const auto& [name, values] : s.constants)
      g[py::str(name)] = array(values, {static_cast<py::ssize_t>(values.size())});
    py::dict entry;
    entry["datasets"] = g;
    entry["attributes"] = attributes(s.attributes, s.clock);
    out[py::str("observables/" + s.name)] = entry;
  }
  for (const auto& s : r.results.dynamics) {
    py::dict g;
    g["waiting_time"] = array(s.waiting, {static_cast<py::ssize_t>(s.waiting.size())});
    g["lag_time"] = array(s.lag, {static_cast<py::ssize_t>(s.lag.size())});
    add_summary(g, s.values, dims({s.waiting.size(), s.lag.size()}, s.value_shape));
    py::dict entry;
    entry["datasets"] = g;
    entry["attributes"] = attributes(s.attributes, s.clock);
    out[py::str("dynamics/all/" + s.name)] = entry;
  }
  if (!r.snapshots.empty()) {
    const auto frames = static_cast<py::ssize_t>(r.snapshots.size());
    const auto N = static_cast<py::ssize_t>(r.config.system.N), d = static_cast<py::ssize_t>(r.config.system.d);
    std::vector<std::int64_t> step;
    std::vector<double> time, tau, position, velocity, edges;
    const auto box = r.config.system.box_edges();
    for (const auto& s : r.snapshots) {
      step.push_back(s.step);
      time.push_back(s.time);
      tau.push_back(s.tau);
      position.insert(position.end(), s.position.begin(), s.position.end());
      velocity.insert(velocity.end(), s.velocity.begin(), s.velocity.end());
      edges.insert(edges.end(), box.begin(), box.end());
    }
    py::dict g;
    g["position/step"] = array(step, {frames});
    g["position/time"] = array(time, {frames});
    g["position/tau"] = array(tau, {frames});
    g["position/value"] = array(position, {frames, N, d});
    g["velocity/step"] = g["position/step"];
    g["velocity/time"] = g["position/time"];
    g["velocity/tau"] = g["position/tau"];
    g["velocity/value"] = array(velocity, {frames, N, d});
    g["box/edges/step"] = g["position/step"];
    g["box/edges/time"] = g["position/time"];
    g["box/edges/value"] = array(edges, {frames, d});
    py::dict entry;
    entry["datasets"] = g;
    entry["attributes"] = py::dict(py::arg("realisation") = r.config.ensemble.first);
    out[py::str("particles/all")] = entry;
  }
  return out;
}

py::dict provenance_dict(const md::io::Provenance& p) {
  py::dict d;
  d["program"] = p.program;
  d["haff_version"] = p.haff_version;
  d["git_commit"] = p.git_commit;
  d["host"] = p.host;
  d["user"] = p.user;
  d["start_time"] = p.start_time;
  d["wall_time_s"] = p.wall_time_s;
  d["command_line"] = p.command_line;
  d["seed"] = p.seed;
  d["first_realisation"] = p.first_realisation;
  d["realisations"] = p.realisations;
  d["notes"] = py::cast(p.notes);
  return d;
}

}  // namespace

void bind_result(py::module_& m) {
  py::class_<Result>(m, "Result")
      .def("groups", &groups)
      .def("write", &Result::write, py::arg("path"), py::arg("force") = false)
      .def_property_readonly("config_toml", [](const Result& r) { return md::config::to_toml(r.config); })
      .def_property_readonly("realisations", [](const Result& r) { return r.results.realisations(); })
      .def_property_readonly("wall_s", [](const Result& r) { return r.wall_s; })
      .def_property_readonly("path", [](const Result& r) { return r.path; })
      .def_property_readonly("provenance",
                             [](const Result& r) -> py::object {
                               if (!r.provenance) return py::none();
                               return provenance_dict(*r.provenance);
                             })
      .def_property_readonly("totals", [](const Result& r) {
        py::dict out;
        for (const auto& [k, t] : r.totals)
          out[py::int_(k)] =
              py::dict(py::arg("collisions") = t.collisions, py::arg("events") = t.events,
                       py::arg("production_collisions") = t.production_collisions, py::arg("tau") = t.tau,
                       py::arg("time") = t.time, py::arg("temperature") = t.temperature, py::arg("wall_s") = t.wall_s);
        return out;
      });
  m.def("read", &read_result, py::arg("path"));
}

}  // namespace haff::python
