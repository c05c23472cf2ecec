// haff: event-driven simulation and kinetic theory of granular gases.
#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands/commands.hpp"
#include "app/commands/subcommand_check.hpp"
#include "haff/git_commit.hpp"
#include "haff/version.hpp"
#include "md/io/h5.hpp"

int main(int argc, char** argv) {
  haff::md::io::h5::skip_library_cleanup_at_exit();
  // A file size limit (ulimit -f) would end haff with SIGXFSZ in the middle of a write, losing the
  // result and leaving the temporary: ignored, the write fails with "File too large" instead, and
  // is reported like a full disk (the finished work is kept, the temporary removed).
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"haff: event-driven molecular dynamics and kinetic theory of granular gases", "haff"};
  app.set_version_flag("--version", std::string("haff ") + haff::version + " (commit " + haff::git_commit + ")");
  app.require_subcommand(1);

  // Registration order is the order of `haff --help`.
  haff::app::register_info(app);
  haff::app::register_run(app);
  haff::app::register_theory(app);
  haff::app::register_validate(app);
  haff::app::register_bench(app);
  haff::app::register_merge(app);
  haff::app::register_export(app);
  haff::app::register_plot(app);

  // A misspelt subcommand is named, with the nearest one (app/commands/subcommand_check.hpp).
  if (const auto message = haff::app::unknown_subcommand(app, argc, argv)) {
    std::cerr << "haff: error: " << *message << '\n';
    return 1;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit with 0, a subcommand's own status (CLI::RuntimeError) is kept, and
    // every command-line error (CLI11's codes 100 to 127) exits with 1 like any other error.
    const int status = app.exit(e);
    if (status == 0 || e.get_name() == "RuntimeError") return status;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "haff: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
