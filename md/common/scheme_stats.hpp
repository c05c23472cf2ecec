#pragma once
// Every solver reports what its scheme did beyond md::Counters through scheme_stats(): the cell
// engine's CellSchemeStats (md/edmd/engine.hpp), the windowed engine's WindowSchemeStats
// (md/edmd/windows/engine.hpp), the DSMC solver's dsmc::SchemeStats. Each names its scheme, so
// that code written for any solver (benchmarks, tests) can tell them apart by what they are.

#include <string_view>
#include <type_traits>
#include <utility>

namespace haff::md {

// "cells", "windows" or "dsmc".
template <class Sim>
inline constexpr std::string_view scheme_name =
    std::remove_cvref_t<decltype(std::declval<const Sim&>().scheme_stats())>::scheme;

}  // namespace haff::md
