// haff: event-driven simulation and kinetic theory of granular gases.
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands/commands.hpp"
#include "haff/git_commit.hpp"
#include "haff/version.hpp"

int main(int argc, char** argv) {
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "haff: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
