// `haff run CONFIG.toml`: load and check the configuration (all errors at once, each naming its
// key), then hand it to run_simulation(). `--check` stops after the check and prints the resolved
// configuration; `--resume CHECKPOINT` continues an interrupted run; `--config-reference` and
// `--observable-reference` print the generated references of docs/config.md and docs/output.md.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/commands/run_signals.hpp"
#include "app/commands/run_simulation.hpp"
#include "app/commands/share_dir.hpp"
#include "md/config/load.hpp"
#include "md/config/serialise.hpp"
#include "md/observers/registry.hpp"
#include "md/run/memory_estimate.hpp"
#include "md/stats/parallel.hpp"

namespace haff::app {

namespace {

struct RunCli {
  std::string config;
  std::vector<std::string> sets;
  std::string realisations;
  std::string output;
  bool output_given = false;  // -o '' is an error, not the configuration's path
  bool check = false;
  bool json = false;
  bool force = false;
  bool quiet = false;
  bool config_reference = false;
  bool observable_reference = false;
  std::string resume;
  std::uint64_t interrupt_after_events = 0;
  std::string raise_signal;
  double progress_interval = 2.0;
};

// "a:b" -> the overrides for realisations a, a+1, ..., b-1.
std::vector<std::string> realisation_overrides(const std::string& range) {
  const auto colon = range.find(':');
  long long a = -1, b = -1;
  std::size_t used_a = 0, used_b = 0;
  try {
    if (colon != std::string::npos) {
      a = std::stoll(range.substr(0, colon), &used_a);
      b = std::stoll(range.substr(colon + 1), &used_b);
    }
  } catch (const std::exception&) {
    a = -1;
  }
  if (colon == std::string::npos || used_a != colon || used_b != range.size() - colon - 1 || a < 0 || b <= a)
    throw CLI::ValidationError("--realisations",
                               fmt::format("\"{}\" is not a range a:b with 0 <= a < b (realisations a to b-1)", range));
  return {fmt::format("ensemble.first={}", a), fmt::format("ensemble.realisations={}", b - a)};
}

int run_command(const RunCli& cli, const std::vector<std::string>& command_line) {
  if (cli.config_reference) {
    std::cout << md::config::reference_markdown();
    return 0;
  }
  if (cli.observable_reference) {
    std::cout << md::observable_reference_markdown();
    return 0;
  }
  // From here a signal has an answer in every phase (app/commands/run_signals.hpp); during set-up
  // nothing can be saved, and the run says so.
  RunSignals signals;
  SimulationOptions options;
  if (!cli.raise_signal.empty()) {
    try {
      options.raise_signal = RunSignals::parse_raise_at(cli.raise_signal);
    } catch (const std::invalid_argument& e) {
      std::cerr << "haff run: " << e.what() << '\n';
      return 1;
    }
  }
  options.force = cli.force;
  options.quiet = cli.quiet;
  options.json = cli.json;
  options.command_line = command_line;
  options.interrupt_after_events = cli.interrupt_after_events;
  options.progress_interval_s = cli.progress_interval;
  if (!cli.resume.empty()) {
    // The checkpoint holds the resolved configuration; anything that would change it is refused.
    if (!cli.config.empty() || !cli.sets.empty() || !cli.realisations.empty() || cli.output_given || cli.check) {
      std::cerr << "haff run: --resume continues the run stored in the checkpoint with its own configuration; "
                   "give it without CONFIG, --set, --realisations, --output or --check\n";
      return 1;
    }
    options.resume = cli.resume;
    return run_simulation(std::nullopt, options, signals);
  }
  if (cli.config.empty()) {
    std::cerr << "haff run: give a configuration file (examples in " << share_path("configs")
              << "), or --resume CHECKPOINT\n";
    return 1;
  }
  if (cli.output_given && cli.output.empty()) {
    std::cerr << "haff run: -o/--output is empty: give the name of the output file\n";
    return 1;
  }
  std::vector<std::string> overrides = cli.sets;
  if (!cli.realisations.empty()) {
    const auto r = realisation_overrides(cli.realisations);
    overrides.insert(overrides.end(), r.begin(), r.end());
  }
  if (!cli.output.empty()) overrides.push_back("output.path=" + cli.output);

  md::config::Loaded loaded;
  try {
    loaded = md::config::load_file(cli.config, overrides);
  } catch (const md::config::ConfigError& e) {
    std::cerr << "haff run: " << cli.config << ": " << e.what() << '\n';
    return 1;
  }
  for (const auto& w : loaded.warnings) std::cerr << "haff run: warning: " << w << '\n';
  if (RunSignals::requested()) {
    std::cerr << "haff run: " << RunSignals::name(RunSignals::received())
              << " received while the configuration was loaded; nothing was run or written\n";
    return RunSignals::exit_status();
  }
  if (cli.check) {
    std::cout << (cli.json ? md::config::to_json(loaded.config) + "\n" : md::config::to_toml(loaded.config));
    // The memory estimate goes to stderr, so that stdout stays the configuration.
    const auto& c = loaded.config;
    const auto memory = md::run::estimate_memory(c, c.ensemble.realisations);
    const auto room = md::run::memory_room(
        std::min<std::int64_t>(md::stats::thread_count(c.ensemble.threads), c.ensemble.realisations));
    std::cerr << "haff run: memory estimate: " << memory.text()
              << (room ? fmt::format("; {} {}", md::run::byte_text(room->bytes), room->source) : std::string()) << '\n';
    if (room && memory.bytes > room->bytes)
      std::cerr << "haff run: warning: the run does not fit here, and `haff run` would refuse to start it: "
                << md::run::does_not_fit_text(memory, *room) << '\n';
    return 0;
  }
  return run_simulation(loaded.config, options, signals);
}

}  // namespace

void register_run(CLI::App& app) {
  auto cli = std::make_shared<RunCli>();
  auto* cmd = app.add_subcommand("run", "Run a simulation described by a TOML configuration");
  cmd->add_option("config", cli->config, "TOML configuration file (examples in " + share_path("configs") + ")");
  cmd->add_option("--resume", cli->resume,
                  "Continue an interrupted run from its checkpoint (checkpoint.path; written every "
                  "checkpoint.interval seconds and on SIGINT/SIGTERM)");
  cmd->add_option("--set", cli->sets,
                  "Override a key before validation: --set production.r=0.9 (value in TOML syntax; repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--realisations", cli->realisations,
                  "Run realisations a to b-1 only (a:b), e.g. one job of a job array; see `haff merge`");
  auto* output_option = cmd->add_option("-o,--output", cli->output, "Output file (sets output.path)");
  cmd->add_flag("--check", cli->check, "Only validate; print the resolved configuration (TOML, or JSON with --json)");
  cmd->add_flag("--json", cli->json, "JSON output (the configuration with --check, a summary line otherwise)");
  cmd->add_flag("--force", cli->force, "Replace an existing output file (and a checkpoint left by an earlier run)");
  cmd->add_flag("-q,--quiet", cli->quiet, "No progress reports on stderr");
  // For tests: an interrupt at a reproducible point, and frequent progress reports.
  cmd->add_option("--interrupt-after-events", cli->interrupt_after_events)->group("");
  // For tests: the process raises a real signal at the start of a phase (setup, equilibration,
  // production, output), e.g. --raise-signal output:SIGTERM.
  cmd->add_option("--raise-signal", cli->raise_signal)->group("");
  cmd->add_option("--progress-interval", cli->progress_interval)->group("");
  cmd->add_flag("--config-reference", cli->config_reference,
                "Print the reference of every configuration key (the generated part of docs/config.md)");
  cmd->add_flag("--observable-reference", cli->observable_reference,
                "Print the table of observables (the generated part of docs/output.md)");
  cmd->callback([cli, output_option] {
    cli->output_given = output_option->count() > 0;
    // The invocation as far as it matters for the result, for the provenance record.
    std::vector<std::string> line{"haff", "run", cli->config};
    for (const auto& s : cli->sets) line.insert(line.end(), {"--set", s});
    if (!cli->realisations.empty()) line.insert(line.end(), {"--realisations", cli->realisations});
    if (cli->output_given) line.insert(line.end(), {"--output", cli->output});
    if (!cli->resume.empty()) line.insert(line.end(), {"--resume", cli->resume});
    const int status = run_command(*cli, line);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace haff::app
