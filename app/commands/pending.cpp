// Subcommands that are part of haff's interface but not yet built into this binary.
// They are listed by `haff --help` and fail clearly instead of pretending to work.
#include <iostream>
#include <stdexcept>
#include <string>

#include "app/commands/commands.hpp"

namespace haff::app {

namespace {
void add_pending(CLI::App& app, const std::string& name, const std::string& description) {
  auto* cmd = app.add_subcommand(name, description + " [not available in this build]");
  cmd->allow_extras();
  cmd->callback([name] {
    std::cerr << "haff " << name << ": not available in this build yet\n";
    throw CLI::RuntimeError(2);
  });
}

std::string description_of(std::string_view name) {
  if (name == "bench") return "End-to-end throughput benchmarks";
  throw std::logic_error("no pending subcommand named " + std::string(name));
}
}  // namespace

void register_pending(CLI::App& app, std::initializer_list<std::string_view> names) {
  for (std::string_view name : names) add_pending(app, std::string(name), description_of(name));
}

}  // namespace haff::app
