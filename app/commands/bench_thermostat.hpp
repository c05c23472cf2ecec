#pragma once
// `haff bench thermostat`: cost of the white-noise thermostat (see bench_thermostat.cpp).

#include <CLI/CLI.hpp>

namespace haff::app {

void register_bench_thermostat(CLI::App& bench);

}  // namespace haff::app
