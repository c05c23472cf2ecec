#pragma once
// The instruction-set level haff was compiled for (cmake/HaffInstructionSet.cmake), for
// `haff info`; and the start-up check that this CPU has it.

#include <string>

namespace haff::app {

struct InstructionSet {
  std::string level;  // x86-64, x86-64-v2, x86-64-v3, x86-64-v4 (or the architecture elsewhere)
  std::string flag;   // what the build asked for: -march=native, -march=x86-64-v3, or "portable"
  bool cpu_has_it = true;
};

[[nodiscard]] InstructionSet instruction_set();

}  // namespace haff::app
