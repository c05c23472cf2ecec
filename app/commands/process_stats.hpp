#pragma once
// Process-level measurements for the benchmark and run summaries: CPU time of this process and
// its peak resident set size.

#include <malloc.h>
#include <sys/resource.h>
#include <time.h>

#include <cstdint>
#include <cstdio>

namespace haff::app {

// CPU seconds used by this process (all threads) so far.
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Peak resident set size of this process, in bytes: the high-water mark since the last
// reset_peak_rss() (Linux /proc/self/status VmHWM), or since the start (getrusage) where that is
// unavailable.
inline std::uint64_t peak_rss_bytes() {
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    unsigned long long kb = 0;
    bool found = false;
    while (std::fgets(line, sizeof line, f) != nullptr)
      if (std::sscanf(line, "VmHWM: %llu kB", &kb) == 1) {
        found = true;
        break;
      }
    std::fclose(f);
    if (found) return static_cast<std::uint64_t>(kb) * 1024u;
  }
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::uint64_t>(u.ru_maxrss) * 1024u;
}

// Resets the high-water mark to the current resident set size (Linux >= 4.0: writing 5 to
// /proc/self/clear_refs), so that peak_rss_bytes() then measures a phase of the run. Returns
// false where unsupported; the peak then covers the whole process.
inline bool reset_peak_rss() {
  // Give memory freed by the set-up phase back to the system first, so it does not count.
  malloc_trim(0);
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (f == nullptr) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace haff::app
