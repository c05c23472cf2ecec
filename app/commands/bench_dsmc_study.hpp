#pragma once
// `haff bench dsmc-study`: the DSMC runs behind the tables of docs/dsmc.md (see bench_dsmc_study.cpp).

#include <CLI/CLI.hpp>

namespace haff::app {

void register_bench_dsmc_study(CLI::App& bench);

}  // namespace haff::app
