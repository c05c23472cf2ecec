// `haff info`: what this binary is (version, commit, build options).
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands/commands.hpp"
#include "app/instruction_set.hpp"
#include "haff/git_commit.hpp"
#include "haff/version.hpp"

namespace haff::app {

namespace {
nlohmann::json build_info() {
  const InstructionSet isa = instruction_set();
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
      // Results do not depend on it (cmake/HaffInstructionSet.cmake); speed does.
      {"instruction_set", isa.level},
      {"instruction_set_flag", isa.flag},
      {"cpu_has_instruction_set", isa.cpu_has_it},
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
      std::cout << fmt::format("{:<24} {}\n", key, value.is_string() ? value.get<std::string>() : value.dump());
  });
}

}  // namespace haff::app
