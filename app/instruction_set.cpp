// The level is read from the compiler's predefined macros in this file, compiled like the rest
// of haff (the x86-64 levels of the psABI: v2 adds SSE4.2 and POPCNT, v3 AVX2, FMA and BMI2, v4
// AVX-512). The start-up check runs before any other code of the program (a constructor of the
// highest priority) and is itself compiled for baseline x86-64, so that a binary built for a
// newer machine says why it cannot run instead of dying of an illegal instruction.
#include "app/instruction_set.hpp"

#include <cstdio>
#include <cstdlib>

namespace haff::app {

namespace {

#if defined(__x86_64__)
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512CD__) && defined(__AVX512DQ__) && \
    defined(__AVX512VL__)
#define HAFF_LEVEL "x86-64-v4"
#elif defined(__AVX2__) && defined(__FMA__) && defined(__BMI2__)
#define HAFF_LEVEL "x86-64-v3"
#elif defined(__SSE4_2__) && defined(__POPCNT__)
#define HAFF_LEVEL "x86-64-v2"
#else
#define HAFF_LEVEL "x86-64"
#endif
#if defined(__GNUC__) && !defined(__clang__)
#define HAFF_CHECK_LEVEL 1
#endif
#elif defined(__aarch64__)
#define HAFF_LEVEL "aarch64"
#else
#define HAFF_LEVEL "unknown"
#endif

#ifdef HAFF_CHECK_LEVEL
__attribute__((target("arch=x86-64"))) bool cpu_has_level() {
  __builtin_cpu_init();
#if defined(__AVX512F__)
  return __builtin_cpu_supports("x86-64-v4");
#elif defined(__AVX2__)
  return __builtin_cpu_supports("x86-64-v3");
#elif defined(__SSE4_2__)
  return __builtin_cpu_supports("x86-64-v2");
#else
  return true;
#endif
}

__attribute__((constructor(101), target("arch=x86-64"))) void check_level_at_start() {
  if (cpu_has_level()) return;
  std::fputs("haff: this binary was built for " HAFF_LEVEL " (" HAFF_INSTRUCTION_SET_FLAG
             " on its build machine) and this CPU does not have it. Build haff on this machine, or configure "
             "with -DHAFF_PORTABLE=ON for a binary that runs on any x86-64.\n",
             stderr);
  std::_Exit(2);
}
#else
bool cpu_has_level() {
  return true;
}
#endif

}  // namespace

InstructionSet instruction_set() {
  return {HAFF_LEVEL, HAFF_INSTRUCTION_SET_FLAG, cpu_has_level()};
}

}  // namespace haff::app
