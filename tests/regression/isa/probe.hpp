#pragma once
// The instruction-set probe (tests/regression/isa/): fixed-seed runs of both event-driven schemes
// and of DSMC, each written out as its whole checkpoint state, every number as its bits. The same
// sources are built twice, at the build's instruction-set level against the library's instances
// and at the portable level with their own, and the two dumps must be the same byte for byte.

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <variant>

#include "md/common/state_arrays.hpp"

namespace haff::md::isa_probe {

// One line per state entry: its name and every value's bits in hexadecimal.
inline void dump(std::FILE* out, const std::string& name, const StateArrays& s) {
  std::fprintf(out, "case %s\n", name.c_str());
  for (const StateArray& e : s.entries()) {
    std::fprintf(out, "%s", e.name.c_str());
    std::visit(
        [&](const auto& values) {
          for (const auto v : values) {
            std::uint64_t bits = 0;
            static_assert(sizeof(v) == sizeof(bits));
            std::memcpy(&bits, &v, sizeof(bits));
            std::fprintf(out, " %016llx", static_cast<unsigned long long>(bits));
          }
        },
        e.values);
    std::fprintf(out, "\n");
  }
}

void run_cells(std::FILE* out);
void run_windows(std::FILE* out);
void run_dsmc(std::FILE* out);

}  // namespace haff::md::isa_probe
