// haff.validate: the validation suite of a tier (validation/suite.hpp), as `haff validate` runs
// it, returned as JSON text (each check as validation::to_json writes it in summary.json's
// details), and, when a report directory is given, the report written as by the command line.
#include <map>

#include <pybind11/stl.h>

#include "python/bindings/bindings.hpp"
#include "validation/report.hpp"
#include "validation/scenario.hpp"
#include "validation/suite.hpp"
#include "validation/synthetic.hpp"

namespace py = pybind11;

namespace haff::python {

namespace {

namespace v = haff::validation;

v::Simulator simulator_named(const std::string& name, const std::map<std::string, double>& bias) {
  if (name == "haff" && bias.empty()) return v::solver_simulator();
  if (name != "synthetic")
    throw std::invalid_argument(name == "haff" ? "synthetic_bias needs simulator=\"synthetic\""
                                               : "simulator " + name + ": use haff or synthetic");
  v::SyntheticOptions o;
  for (const auto& [key, value] : bias) {
    double* b = v::synthetic_bias(o, key);
    if (!b) throw std::invalid_argument("synthetic_bias " + key + ": use one of " + v::synthetic_bias_names());
    *b = value;
  }
  return v::synthetic_simulator(o);
}

std::string validate(const std::string& tier, const std::vector<std::string>& only, const std::string& simulator,
                     int threads, const std::vector<std::string>& sets, const std::string& scenarios,
                     const std::string& plot_script, const std::string& report, bool plots, const py::object& log,
                     const std::map<std::string, double>& synthetic_bias) {
  v::SuiteOptions options;
  options.tier = v::parse_tier(tier);
  options.only = only;
  options.extra_overrides = sets;
  if (threads != 0) options.extra_overrides.push_back("ensemble.threads=" + std::to_string(threads));
  if (!report.empty()) options.results_directory = std::filesystem::path(report) / "results";
  if (!log.is_none())
    options.log = [&log](const std::string& line) {
      py::gil_scoped_acquire gil;
      log(line);
    };
  const auto loaded = v::load_scenarios(scenarios);
  const auto sim = simulator_named(simulator, synthetic_bias);
  v::SuiteResult suite;
  {
    py::gil_scoped_release released;
    suite = v::run_suite(loaded, sim, options);
    if (!report.empty()) {
      v::ReportOptions ro;
      ro.directory = report;
      ro.command_line = "haff.validate(tier=\"" + tier + "\")";
      ro.plots = plots;
      ro.plot_script = plot_script;
      v::write_report(suite, ro);
    }
  }
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& c : suite.checks) checks.push_back(v::to_json(c));
  nlohmann::json counts;
  for (const auto& [status, n] : suite.counts()) counts[v::to_string(status)] = n;
  return nlohmann::json{{"tier", tier},     {"simulator", suite.simulator}, {"synthetic", suite.synthetic},
                        {"counts", counts}, {"failed", suite.failed()},     {"checks", checks}}
      .dump();
}

}  // namespace

void bind_validate(py::module_& m) {
  m.def("validate", &validate, py::arg("tier"), py::arg("only"), py::arg("simulator"), py::arg("threads"),
        py::arg("sets"), py::arg("scenarios"), py::arg("plot_script"), py::arg("report") = "", py::arg("plots") = false,
        py::arg("log") = py::none(), py::arg("synthetic_bias") = std::map<std::string, double>{});
}

}  // namespace haff::python
