#include "md/dsmc/instances.hpp"

namespace haff::md::dsmc {

#define HAFF_DSMC_INSTANTIATE(D, K, T) template class Simulation<D, K, T>;
HAFF_DSMC_INSTANCES(HAFF_DSMC_INSTANTIATE)
#undef HAFF_DSMC_INSTANTIATE

}  // namespace haff::md::dsmc
