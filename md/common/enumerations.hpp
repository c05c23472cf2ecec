#pragma once
// The enumerations the solvers and the configuration share, defined once. The configuration uses
// them as they are (md/config/config.hpp), with their TOML names in one table there (name(),
// EnumNames, parse_name); the solvers never parse names.

namespace haff::md {

// Distribution of the initial velocity components (md/init/velocities.hpp).
enum class VelocityDistribution { gaussian, uniform };
// Initial placement of the particles (md/init/placement.hpp).
enum class Placement { random, lattice };
// Distribution of the white-noise kick components, variance 1/12 (md/thermostats/noise.hpp).
enum class NoiseDistribution { uniform, gaussian };
// The clock of a sample point: tau = 2 (collisions) / N, or physical time ("t" in a configuration).
enum class Clock { tau, time };
// The DSMC collision kernel (md/dsmc/kernels.hpp).
enum class DsmcKernel { hard_sphere, maxwell };
// How white noise acts on a mixture's species (md/dsmc/simulation.hpp; docs/theory.md section 14):
// the same random force on every particle (velocity kicks scale as mean mass / m_i), or the same
// velocity kick for every particle. One species: the same kicks either way.
enum class NoiseScaling { force, velocity };

}  // namespace haff::md
