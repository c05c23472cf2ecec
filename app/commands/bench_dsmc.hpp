#pragma once
// `haff bench dsmc`: throughput of the DSMC solver (see bench_dsmc.cpp).

#include <CLI/CLI.hpp>

namespace haff::app {

void register_bench_dsmc(CLI::App& bench);

}  // namespace haff::app
