#pragma once
// Each subcommand of `haff` registers itself on the top-level CLI11 app.

#include <CLI/CLI.hpp>

namespace haff::app {

void register_info(CLI::App& app);
void register_run(CLI::App& app);
void register_merge(CLI::App& app);
// `haff export` (app/commands/export.cpp).
void register_export(CLI::App& app);
// `haff plot snapshot` (app/commands/plot.cpp).
void register_plot(CLI::App& app);
// `haff validate` (app/commands/validate.cpp).
void register_validate(CLI::App& app);
// `haff theory` and its subcommands (app/commands/theory*.cpp).
void register_theory(CLI::App& app);
// `haff bench` and its subcommands (app/commands/bench*.cpp).
void register_bench(CLI::App& app);

}  // namespace haff::app
