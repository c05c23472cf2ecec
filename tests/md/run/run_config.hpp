#pragma once
// A small configuration that exercises every recorder, for the run-driver tests.

#include <string>
#include <vector>

#include "md/config/load.hpp"

namespace haff::md::run::testing {

inline const char* small_toml = R"(
[system]
N = 200
n = 0.05
seed = 3
[equilibration]
tau = 5.0
[production]
r = 0.9
tau_max = 10.0
[sampling]
observables = ["time", "tau", "collisions", "temperature", "kinetic_energy", "collision_rate",
               "velocity_moments", "pressure"]
two_time = ["velocity_autocorrelation", "mean_square_displacement"]
tau_w = [0.0, 2.0]
[sampling.tau]
spacing = "linear"
start = 0.0
points = 11
[sampling.t]
spacing = "linear"
start = 0.0
stop = 3.0
points = 4
[sampling.lag]
spacing = "linear"
start = 0.0
points = 5
[sampling.histogram]
tau = [0.0, 10.0]
bins = 10
[ensemble]
realisations = 4
[output]
snapshots = [5.0]
[checkpoint]
interval = 0.0
)";

inline config::RunConfig small_config(const std::vector<std::string>& overrides = {}) {
  return config::load_string(small_toml, "small.toml", overrides).config;
}

}  // namespace haff::md::run::testing
