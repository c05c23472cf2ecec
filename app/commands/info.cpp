// `haff info`: what this binary is (version, commit, build options).
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/commands.hpp"
#include "haff/git_commit.hpp"
#include "haff/version.hpp"

namespace haff::app {

namespace {
nlohmann::json build_info() {
  return {
      {"version", haff::version},
      {"git_commit", haff::git_commit},
      {"compiler", __VERSION__},
#ifdef NDEBUG
      {"assertions", false},
#else
      {"assertions", true},
#endif
#ifdef HAFF_HAVE_MPI
      {"mpi", true},
#else
      {"mpi", false},
#endif
  };
}
}  // namespace

void register_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print the version, git commit and build options");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([json] {
    const auto info = build_info();
    if (*json) {
      std::cout << info.dump() << '\n';
      return;
    }
    for (const auto& [key, value] : info.items())
      std::cout << fmt::format("{:<12} {}\n", key, value.is_string() ? value.get<std::string>() : value.dump());
  });
}

}  // namespace haff::app
