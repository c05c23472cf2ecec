#pragma once
// The windowed engine (md/edmd/windows/engine.hpp) in the run driver: built, restored and
// reconfigured like the cell engine (md/run/solvers.hpp, one SolverOps for every event-driven
// scheme), and the rule that picks between the two schemes (engine.scheme).

#include <cstdint>

#include "md/config/config.hpp"
#include "md/config/engine_scheme.hpp"
#include "md/edmd/windows/instances.hpp"
#include "md/run/solvers.hpp"

namespace haff::md::run {

// The scheme engine.scheme chooses (md/config/engine_scheme.hpp).
using config::uses_windows;

}  // namespace haff::md::run
