// haff.run: the ensemble through md/run's run_ensemble, as `haff run` runs it
// (app/commands/run_simulation.cpp), with the GIL released while it runs.
//
// Ctrl-C: while the GIL is released, Python's own SIGINT handler only notes the signal. The
// supervising thread (this one, the interpreter's main thread) looks at it every
// signal_check_s in the progress callback (PyErr_CheckSignals); KeyboardInterrupt raised there
// stops every running realisation at its next chunk of events, the pool is joined and the
// exception reaches the caller. A progress callback that raises stops the run the same way.
#include <chrono>
#include <utility>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "md/run/engine_types.hpp"
#include "md/run/ensemble.hpp"
#include "md/run/memory_estimate.hpp"
#include "md/stats/parallel.hpp"
#include "python/bindings/bindings.hpp"
#include "python/bindings/config.hpp"
#include "python/bindings/result.hpp"

namespace py = pybind11;

namespace haff::python {

namespace {

constexpr double signal_check_s = 0.1;

py::dict progress_dict(const md::run::EnsembleProgress& p) {
  py::list running;
  for (const auto& r : p.running)
    running.append(py::dict(py::arg("realisation") = r.realisation, py::arg("phase") = md::run::name(r.phase),
                            py::arg("tau") = r.tau, py::arg("time") = r.time, py::arg("temperature") = r.temperature,
                            py::arg("collisions") = r.collisions, py::arg("fraction") = r.fraction));
  return py::dict(py::arg("wall_s") = p.wall_s, py::arg("realisations") = p.realisations,
                  py::arg("finished") = p.finished, py::arg("running") = running, py::arg("collisions") = p.collisions,
                  py::arg("collisions_per_s") = p.collisions_per_s, py::arg("fraction") = p.fraction,
                  py::arg("eta_s") = p.eta_s);
}

Result run(const Config& given, const py::object& progress, double progress_interval_s, const std::string& command) {
  const md::config::RunConfig& config = given.resolved();
  md::run::check_available(config);
  const auto memory = md::run::estimate_memory(config, config.ensemble.realisations);
  const auto threads =
      std::min<std::int64_t>(md::stats::thread_count(config.ensemble.threads), config.ensemble.realisations);
  if (const auto room = md::run::memory_room(threads); room && memory.bytes > room->bytes)
    throw std::runtime_error(md::run::does_not_fit_text(memory, *room));

  md::run::RunOptions ro;
  ro.progress_interval_s = signal_check_s;
  auto next_report = std::chrono::steady_clock::now();
  const auto report_every = std::chrono::duration<double>(progress_interval_s);
  ro.progress = [&](const md::run::EnsembleProgress& p) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    const auto now = std::chrono::steady_clock::now();
    if (!progress.is_none() && now >= next_report) {
      next_report = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(report_every);
      progress(progress_dict(p));
    }
  };
  md::run::EnsembleRun ensemble;
  {
    py::gil_scoped_release released;
    ensemble = md::run::run_ensemble(config, ro);
  }
  // Without a checkpoint an interrupt is the only way to stop early, and it raised above.
  if (ensemble.interrupted) throw std::runtime_error("the run stopped before every realisation finished");
  Result r;
  r.config = config;
  r.results = std::move(ensemble.results);
  r.snapshots = std::move(ensemble.snapshots);
  r.totals = std::move(ensemble.totals);
  r.wall_s = ensemble.wall_s;
  r.command_line = command;
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("config"), py::arg("progress") = py::none(), py::arg("progress_interval_s") = 0.5,
        py::arg("command_line") = "haff.run");
  m.def("thread_count", &md::stats::thread_count, py::arg("threads"));
}

}  // namespace haff::python
