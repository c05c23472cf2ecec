// `haff merge OUT.h5 IN1.h5 IN2.h5 ...`: one output from the files of a job array (each job run
// with `haff run --realisations a:b`), identical to a single run over all their realisations.
#include <csignal>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/commands/commands.hpp"
#include "app/commands/run_signals.hpp"
#include "md/io/h5.hpp"
#include "md/io/merge.hpp"

namespace haff::app {

void register_merge(CLI::App& app) {
  struct Options {
    std::string output;
    std::vector<std::string> inputs;
    bool force = false;
    std::string raise_signal;
  };
  auto opts = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("merge", "Merge ensemble output files from a job array");
  cmd->add_option("output", opts->output, "Merged output file")->required();
  cmd->add_option("inputs", opts->inputs, "Output files of `haff run --realisations a:b`, in any order")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--force", opts->force, "Replace an existing output file");
  // For tests: raise this signal (e.g. SIGTERM) once the output's temporary file holds the results.
  cmd->add_option("--raise-signal", opts->raise_signal)->group("");
  cmd->callback([opts] {
    remove_temporaries_on_signal();
    std::function<void()> hook;
    if (!opts->raise_signal.empty()) {
      try {
        const int s = RunSignals::parse_raise_at("output:" + opts->raise_signal).signal_number;
        hook = [s] { std::raise(s); };
      } catch (const std::invalid_argument& e) {
        std::cerr << "haff merge: " << e.what() << '\n';
        throw CLI::RuntimeError(1);
      }
    }
    std::string line = "haff merge " + opts->output;
    for (const auto& in : opts->inputs) line += " " + in;
    std::vector<std::filesystem::path> inputs(opts->inputs.begin(), opts->inputs.end());
    try {
      const auto report = md::io::merge_files(inputs, opts->output, opts->force, line, hook);
      for (const auto& w : report.warnings) std::cerr << "haff merge: warning: " << w << '\n';
      std::cerr << fmt::format("haff merge: wrote {}: realisations {}:{} from {} files\n", report.output.string(),
                               report.first, report.first + report.realisations, inputs.size());
    } catch (const md::io::Error& e) {
      std::cerr << "haff merge: " << e.what() << '\n';
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace haff::app
