// One realisation and one theory call through an installed haff: prints the realisation's totals
// and the steady temperature, which the test compares with the installed CLI's.
#include <cstdio>

#include <haff/md/config/load.hpp>
#include <haff/md/run/realisation.hpp>
#include <haff/theory/steady_state.hpp>
#include <haff/version.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto config = haff::md::config::load_file(argv[1]).config;
  const auto result = haff::md::run::run_realisation(haff::md::run::make_plan(config), 0);
  const auto steady = haff::theory::steady_state({.d = 3, .n = 0.02}, 0.8, {.amplitude = 0.001, .particles = 500000});
  std::printf("version %s\ncollisions %llu\nproduction_collisions %llu\nTs %.17g\n", haff::version,
              static_cast<unsigned long long>(result.totals.collisions),
              static_cast<unsigned long long>(result.totals.production_collisions), steady.Ts);
}
