#pragma once
// The DSMC instantiations compiled once into haff_md (md/dsmc/simulation.cpp): both dimensions,
// both kernels, free cooling. Other thermostats instantiate Simulation where they are used.

#include "md/dsmc/kernels.hpp"
#include "md/dsmc/simulation.hpp"
#include "md/thermostats/none.hpp"

namespace haff::md::dsmc {

#define HAFF_DSMC_INSTANCES(X)               \
  X(2, HardSphereKernel<2>, NoThermostat<2>) \
  X(3, HardSphereKernel<3>, NoThermostat<3>) \
  X(2, MaxwellKernel<2>, NoThermostat<2>)    \
  X(3, MaxwellKernel<3>, NoThermostat<3>)

#define HAFF_DSMC_EXTERN(D, K, T) extern template class Simulation<D, K, T>;
HAFF_DSMC_INSTANCES(HAFF_DSMC_EXTERN)
#undef HAFF_DSMC_EXTERN

}  // namespace haff::md::dsmc
