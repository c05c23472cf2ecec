// The windowed scheme's cases (engine_cases.hpp): the library's instances, or at the portable
// level instances of this file's own.
#ifdef HAFF_ISA_PROBE_OWN_INSTANCES
#include "md/edmd/windows/engine.hpp"
#else
#include "md/edmd/windows/instances.hpp"
#endif
#include "tests/regression/isa/engine_cases.hpp"

namespace haff::md::isa_probe {

void run_windows(std::FILE* out) {
  engine_cases<windows::Engine>(out, "windows");
}

}  // namespace haff::md::isa_probe
