// haff-isa-probe OUTPUT: writes the probe's dump (probe.hpp) to OUTPUT.
#include <cstdio>
#include <exception>

#include "tests/regression/isa/probe.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT\n", argv[0]);
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (out == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  try {
    haff::md::isa_probe::run_cells(out);
    haff::md::isa_probe::run_windows(out);
    haff::md::isa_probe::run_dsmc(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return std::fclose(out) == 0 ? 0 : 1;
}
