// `haff validate`: run the validation scenarios of a tier, compare every measurement with its
// kinetic-theory prediction, write the report (docs/validation.md).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/commands/share_dir.hpp"
#include "md/config/serialise.hpp"
#include "md/run/ensemble.hpp"
#include "validation/checks/check_kind.hpp"
#include "validation/reference.hpp"
#include "validation/report.hpp"
#include "validation/scenario.hpp"
#include "validation/suite.hpp"
#include "validation/synthetic.hpp"

namespace haff::app {

namespace {

namespace v = haff::validation;

struct ValidateCli {
  std::string tier = "quick";
  std::string report;
  std::string scenarios = share_path("scenarios");
  std::string plot_script = share_path("scripts/plot_report.py");
  std::vector<std::string> only;
  std::string simulator = "haff";
  std::string results;
  bool save_results = false;
  int threads = 0;
  std::vector<std::string> sets;
  double false_alarm = v::default_suite_false_alarm;
  bool no_plots = false;
  std::string figure_formats = "png,pdf";
  bool list = false;
  std::string write_configs;
  bool quiet = false;
  std::string reference;
  std::string write_reference;
  std::string compare;
  bool allow_synthetic_reference = false;
  std::vector<std::string> synthetic_bias;
  bool check_reference = false;
};

// Exit statuses: 0 no check failed, 1 a check (or regression) failed, 2 the harness could not run.
constexpr int failed_checks = 1;
constexpr int harness_error = 2;

v::Simulator choose_simulator(const ValidateCli& cli) {
  if (!cli.results.empty()) return v::stored_results_simulator(cli.results, v::capability::all());
  if (cli.simulator == "haff" || cli.simulator == "edmd") {  // edmd: the old name
    if (cli.quiet) return v::solver_simulator();
    // A scenario's ensemble can run for minutes: its progress, as haff run shows it.
    return v::solver_simulator([](const md::run::EnsembleProgress& p) {
      std::cerr << fmt::format("haff validate:   {} of {} realisations done, {:.0f}%, {:.3g} collisions/s{}\n",
                               p.finished, p.realisations, 100.0 * p.fraction, p.collisions_per_s,
                               p.eta_s >= 0.0 ? fmt::format(", ETA {:.0f} s", p.eta_s) : std::string());
    });
  }
  if (cli.simulator == "synthetic") {
    v::SyntheticOptions o;
    for (const auto& b : cli.synthetic_bias) {
      const auto eq = b.find('=');
      if (eq == std::string::npos || !v::synthetic_bias(o, b.substr(0, eq)))
        throw std::invalid_argument("--synthetic-bias " + b + ": use NAME=VALUE with NAME one of " +
                                    v::synthetic_bias_names());
      *v::synthetic_bias(o, b.substr(0, eq)) = std::stod(b.substr(eq + 1));
    }
    return v::synthetic_simulator(o);
  }
  throw std::invalid_argument("--simulator " + cli.simulator + ": use haff or synthetic");
}

std::string command_line(const ValidateCli& cli) {
  std::string s = "haff validate --tier " + cli.tier;
  if (!cli.report.empty()) s += " --report " + cli.report;
  for (const auto& o : cli.only) s += " --only " + o;
  if (cli.simulator != "haff") s += " --simulator " + cli.simulator;
  for (const auto& b : cli.synthetic_bias) s += " --synthetic-bias " + b;
  if (!cli.results.empty()) s += " --results " + cli.results;
  if (cli.threads) s += fmt::format(" --threads {}", cli.threads);
  for (const auto& o : cli.sets) s += " --set " + o;
  if (cli.false_alarm != v::default_suite_false_alarm) s += fmt::format(" --false-alarm {}", cli.false_alarm);
  if (!cli.reference.empty()) s += " --reference " + cli.reference;
  if (!cli.write_reference.empty()) s += " --write-reference " + cli.write_reference;
  return s;
}

void print_list(const std::vector<v::Scenario>& scenarios, v::Tier tier, const v::Simulator& sim,
                const std::vector<std::string>& extra, const std::vector<std::string>& only) {
  double total = 0;
  std::cout << fmt::format("{:<44} {:>8} {:>5} {:>8} {:>12}  {}\n",
                           "variant (" + std::string(v::to_string(tier)) + " tier)", "N", "R", "tau_max", "collisions",
                           "status");
  for (const auto& s : scenarios)
    for (const auto& var : s.variants(tier)) {
      if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end() &&
          std::find(only.begin(), only.end(), var.name) == only.end())
        continue;
      std::string status = "runs";
      const auto missing = sim.missing(s.requires_);
      if (!missing.empty()) {
        status = "skipped: needs";
        for (const auto& m : missing) status += " " + m;
      } else if (!sim.simulate) {
        status = "skipped: no simulator in this build";
      }
      try {
        const auto c = s.configuration(var, extra).config;
        const double coll = v::estimated_collisions(c);
        total += std::isfinite(coll) ? coll : 0.0;
        std::cout << fmt::format("{:<44} {:>8} {:>5} {:>8} {:>12.3g}  {}\n", var.name, c.system.N,
                                 c.ensemble.realisations, c.production.tau_max.value_or(0.0), coll, status);
      } catch (const std::exception& e) {
        std::cout << fmt::format("{:<44} {:>8} {:>5} {:>8} {:>12}  {} (configuration does not load in this build)\n",
                                 var.name, "-", "-", "-", "-", status);
      }
    }
  std::cout << fmt::format("total: about {:.3g} collisions\n", total);
}

int validate_command(const ValidateCli& cli) {
  if (cli.check_reference) {
    std::cout << v::check_reference_markdown();
    return 0;
  }
  const v::Tier tier = v::parse_tier(cli.tier);
  if (!cli.compare.empty()) {
    // Compare a summary written earlier with a reference, without running anything.
    if (cli.reference.empty()) throw std::invalid_argument("--compare needs --reference FILE");
    std::ifstream in(cli.compare);
    if (!in) throw std::runtime_error("cannot read " + cli.compare);
    const auto summary = nlohmann::json::parse(in);
    const auto ref = v::read_reference(cli.reference);
    const auto checks = v::compare_with_reference(v::measurements_of(summary), ref, cli.false_alarm);
    std::size_t failed = 0, passed = 0, skipped = 0;
    for (const auto& c : checks) {
      const auto st = c.status();
      failed += st == v::Status::fail;
      passed += st == v::Status::pass;
      skipped += st == v::Status::skipped;
      if (st == v::Status::fail)
        std::cout << fmt::format("FAIL {}: {} against reference {} (|diff| > {}; {})\n", c.name, c.measured,
                                 c.predicted, c.tolerance(), c.note);
    }
    std::cout << fmt::format("regression against {}: {} pass, {} fail, {} skipped\n", cli.reference, passed, failed,
                             skipped);
    return failed ? failed_checks : 0;
  }

  const auto scenarios = v::load_scenarios(cli.scenarios);
  const v::Simulator sim = choose_simulator(cli);
  std::vector<std::string> extra = cli.sets;
  if (cli.threads) extra.push_back(fmt::format("ensemble.threads={}", cli.threads));
  if (cli.list) {
    print_list(scenarios, tier, sim, extra, cli.only);
    return 0;
  }
  if (!cli.write_configs.empty()) {
    // The tier's resolved configurations, for running them elsewhere (e.g. `mpirun haff run` on a
    // cluster for the full tier) and evaluating the results with --results.
    std::filesystem::create_directories(cli.write_configs);
    std::size_t written = 0;
    for (const auto& s : scenarios)
      for (const auto& var : s.variants(tier)) {
        if (!cli.only.empty() && std::find(cli.only.begin(), cli.only.end(), s.name) == cli.only.end() &&
            std::find(cli.only.begin(), cli.only.end(), var.name) == cli.only.end())
          continue;
        auto overrides = extra;
        overrides.push_back("output.path=" + v::safe_name(var.name) + ".h5");
        md::config::RunConfig c;
        try {
          c = s.configuration(var, overrides).config;
        } catch (const std::exception& e) {
          std::cerr << "haff validate: " << var.name << ": not written (" << e.what() << ")\n";
          continue;
        }
        const auto file = std::filesystem::path(cli.write_configs) / (v::safe_name(var.name) + ".toml");
        std::ofstream(file) << "# " << var.name << " (" << cli.tier
                            << " tier), written by haff validate --write-configs\n"
                            << md::config::to_toml(c);
        ++written;
      }
    std::cout << fmt::format(
        "{} configurations written to {}; run each with `haff run FILE` (mpirun for many ranks) in "
        "that directory, then `haff validate --tier {} --results {}`\n",
        written, cli.write_configs, cli.tier, cli.write_configs);
    return 0;
  }
  const std::string report_dir = cli.report.empty() ? "out/validation/" + cli.tier : cli.report;
  v::SuiteOptions options;
  options.tier = tier;
  options.suite_false_alarm = cli.false_alarm;
  options.only = cli.only;
  options.extra_overrides = extra;
  options.results_directory = std::filesystem::path(report_dir) / "results";
  options.save_results = cli.save_results;
  if (!cli.quiet) options.log = [](const std::string& line) { std::cerr << "haff validate: " << line << '\n'; };
  const v::SuiteResult suite = v::run_suite(scenarios, sim, options);

  v::ReportOptions ro;
  ro.directory = report_dir;
  ro.command_line = command_line(cli);
  ro.plots = !cli.no_plots;
  ro.figure_formats = cli.figure_formats;
  ro.plot_script = cli.plot_script;
  if (!cli.reference.empty()) {
    if (std::filesystem::exists(cli.reference)) {
      ro.regression =
          v::compare_with_reference(v::measurements_of(suite), v::read_reference(cli.reference), cli.false_alarm);
      ro.regression_reference = cli.reference;
    } else {
      std::cerr << "haff validate: no reference " << cli.reference
                << " yet: nothing to compare with (see docs/validation.md, "
                << "\"References\")\n";
    }
  }
  const auto files = v::write_report(suite, ro);
  if (!cli.write_reference.empty()) {
    v::write_reference(v::make_reference(suite, ro.command_line, cli.allow_synthetic_reference), cli.write_reference);
    std::cerr << "haff validate: wrote the reference " << cli.write_reference << '\n';
  }

  const auto counts = suite.counts();
  std::size_t regression_failed = 0;
  for (const auto& c : ro.regression) regression_failed += c.status() == v::Status::fail;
  std::cout << fmt::format(
      "{} tier{}: {} pass, {} fail, {} deviation, {} skipped (alpha = {} over {} checks){}; report in {}\n", cli.tier,
      suite.synthetic ? " (SYNTHETIC DATA)" : "", counts.at(v::Status::pass), counts.at(v::Status::fail),
      counts.at(v::Status::deviation), counts.at(v::Status::skipped), suite.tolerances.suite_false_alarm,
      suite.tolerances.statistical_checks,
      ro.regression.empty() ? "" : fmt::format("; regression: {} fail of {}", regression_failed, ro.regression.size()),
      report_dir);
  if (!files.plot_error.empty()) std::cerr << "haff validate: warning: " << files.plot_error << '\n';
  for (const auto& c : suite.checks)
    if (c.status() == v::Status::fail)
      std::cerr << fmt::format("haff validate: FAIL {}: measured {} ± {}, predicted {}, tolerance {}{}\n", c.name,
                               c.measured, c.stderr_, c.predicted,
                               c.expect_agreement && !c.skipped ? c.tolerance() : NAN,
                               c.note.empty() ? "" : " (" + c.note + ")");
  return (suite.failed() || regression_failed) ? failed_checks : 0;
}

}  // namespace

void register_validate(CLI::App& app) {
  auto cli = std::make_shared<ValidateCli>();
  auto* cmd = app.add_subcommand("validate", "Run validation scenarios and write a theory-versus-simulation report");
  cmd->add_option("--tier", cli->tier,
                  "quick (minutes, part of make test), standard (make validate) or full (the paper's scale)")
      ->capture_default_str();
  cmd->add_option("--report", cli->report, "Report directory (default out/validation/<tier>)");
  cmd->add_option("--scenarios", cli->scenarios, "Directory of scenario files")->capture_default_str();
  cmd->add_option("--plot-script", cli->plot_script, "The matplotlib script that draws the figures")
      ->capture_default_str();
  cmd->add_option("--only", cli->only, "Run only these scenarios or variants (repeatable)");
  cmd->add_option("--simulator", cli->simulator,
                  "haff (this build's solvers: EDMD or DSMC as each scenario's system.solver says; edmd is accepted as "
                  "the old name) or synthetic (data drawn around the theory: a self-test of "
                  "the harness, marked as such in the report)")
      ->capture_default_str();
  cmd->add_option("--synthetic-bias", cli->synthetic_bias,
                  "With --simulator synthetic: inject a systematic error NAME=VALUE (" + v::synthetic_bias_names() +
                      ") to see the harness fail");
  cmd->add_option("--results", cli->results, "Evaluate stored H5MD results from this directory instead of simulating");
  cmd->add_flag("--save-results", cli->save_results, "Write every scenario's results as H5MD to <report>/results");
  cmd->add_option("--threads", cli->threads,
                  "Threads of the ensemble runner (sets ensemble.threads; 0: the scenario's)");
  cmd->add_option("--set", cli->sets, "Override a configuration key in every scenario (key=value)");
  cmd->add_option("--false-alarm", cli->false_alarm, "Family-wise false-alarm rate of the suite (Bonferroni)")
      ->capture_default_str();
  cmd->add_flag("--no-plots", cli->no_plots, "Do not draw figures (no matplotlib)");
  cmd->add_option("--figure-formats", cli->figure_formats, "Formats the figures are written in (png, pdf, svg)")
      ->capture_default_str();
  cmd->add_flag("--check-reference", cli->check_reference,
                "Print the reference table of the check kinds (docs/validation.md) and exit");
  cmd->add_flag("--list", cli->list, "List the tier's scenarios, sizes and estimated collisions, and exit");
  cmd->add_flag("-q,--quiet", cli->quiet, "No progress lines on stderr");
  cmd->add_option("--write-configs", cli->write_configs,
                  "Write the tier's resolved run configurations to this directory (to run them with haff run, e.g. "
                  "under MPI, and evaluate with --results), and exit");
  cmd->add_option("--reference", cli->reference,
                  "Compare the measurements with this statistical reference (data/reference/<tier>.json) if it exists");
  cmd->add_option("--write-reference", cli->write_reference, "Write this run's measurements as a new reference");
  cmd->add_flag("--allow-synthetic-reference", cli->allow_synthetic_reference,
                "Allow --write-reference from synthetic data (tests of the mechanism only)");
  cmd->add_option("--compare", cli->compare, "Compare an existing summary.json with --reference, without running");
  cmd->callback([cli] {
    int status = 0;
    try {
      status = validate_command(*cli);
    } catch (const std::exception& e) {
      std::cerr << "haff validate: error: " << e.what() << '\n';
      status = harness_error;
    }
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace haff::app
