#pragma once
// CPU time of the calling thread, for the solvers' own accounts of where their time goes (not
// part of any result or saved state).

#include <time.h>

namespace haff::md {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace haff::md
