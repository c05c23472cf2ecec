#pragma once
// Each subcommand of `haff` registers itself on the top-level CLI11 app.

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string_view>

namespace haff::app {

void register_info(CLI::App& app);
void register_run(CLI::App& app);
void register_merge(CLI::App& app);
// `haff validate` (app/commands/validate.cpp).
void register_validate(CLI::App& app);
// `haff theory` and its subcommands (app/commands/theory*.cpp).
void register_theory(CLI::App& app);
// Subcommands whose implementation is not part of this build yet: they say so and exit 2.
// Registered by name so that main.cpp keeps the canonical order of `haff --help`.
void register_pending(CLI::App& app, std::initializer_list<std::string_view> names);

}  // namespace haff::app
