#pragma once
// The DSMC instantiations compiled once into haff_md (md/dsmc/simulation.cpp): both dimensions,
// both kernels, and the thermostats a run configuration can choose
// (md/thermostats/thermostat_list.hpp).

#include "md/dsmc/kernels.hpp"
#include "md/dsmc/simulation.hpp"
#include "md/thermostats/thermostat_list.hpp"

namespace haff::md::dsmc {

// X(D, Kernel, Thermostat) for every instance: both kernels with every thermostat of
// md/thermostats/thermostat_list.hpp.
#define HAFF_DSMC_INSTANCES_FOR(T, X) \
  X(2, HardSphereKernel<2>, T<2>)     \
  X(3, HardSphereKernel<3>, T<3>)     \
  X(2, MaxwellKernel<2>, T<2>)        \
  X(3, MaxwellKernel<3>, T<3>)
#define HAFF_DSMC_INSTANCES(X) HAFF_MD_THERMOSTATS(HAFF_DSMC_INSTANCES_FOR, X)

#define HAFF_DSMC_EXTERN(D, K, T) extern template class Simulation<D, K, T>;
HAFF_DSMC_INSTANCES(HAFF_DSMC_EXTERN)
#undef HAFF_DSMC_EXTERN

}  // namespace haff::md::dsmc
