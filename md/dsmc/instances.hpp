#pragma once
// The DSMC instantiations compiled once into haff_md (md/dsmc/simulation.cpp): both dimensions,
// both kernels, and the thermostats a run configuration can choose (md/run/engine_types.hpp).
// Other thermostats instantiate Simulation where they are used.

#include "md/dsmc/kernels.hpp"
#include "md/dsmc/simulation.hpp"
#include "md/thermostats/none.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"

namespace haff::md::dsmc {

#define HAFF_DSMC_INSTANCES_FOR(X, T) \
  X(2, HardSphereKernel<2>, T<2>)     \
  X(3, HardSphereKernel<3>, T<3>)     \
  X(2, MaxwellKernel<2>, T<2>)        \
  X(3, MaxwellKernel<3>, T<3>)
#define HAFF_DSMC_INSTANCES(X)             \
  HAFF_DSMC_INSTANCES_FOR(X, NoThermostat) \
  HAFF_DSMC_INSTANCES_FOR(X, WhiteNoise)   \
  HAFF_DSMC_INSTANCES_FOR(X, WhiteNoisePoisson)

#define HAFF_DSMC_EXTERN(D, K, T) extern template class Simulation<D, K, T>;
HAFF_DSMC_INSTANCES(HAFF_DSMC_EXTERN)
#undef HAFF_DSMC_EXTERN

}  // namespace haff::md::dsmc
