// The cell scheme's cases (engine_cases.hpp): the library's instances, or at the portable level
// instances of this file's own.
#ifdef HAFF_ISA_PROBE_OWN_INSTANCES
#include "md/edmd/engine.hpp"
#else
#include "md/edmd/instances.hpp"
#endif
#include "tests/regression/isa/engine_cases.hpp"

namespace haff::md::isa_probe {

void run_cells(std::FILE* out) {
  engine_cases<Engine>(out, "cells");
}

}  // namespace haff::md::isa_probe
