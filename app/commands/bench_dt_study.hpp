#pragma once
// `haff bench dt-study`: kick-interval convergence study (see bench_dt_study.cpp).

#include <CLI/CLI.hpp>

namespace haff::app {

void register_bench_dt_study(CLI::App& bench);

}  // namespace haff::app
