#include "md/edmd/instances.hpp"

namespace haff::md {

#define HAFF_MD_INSTANTIATE_ENGINE(D, R, T) template class Engine<D, R, T>;
HAFF_MD_ENGINE_INSTANCES(HAFF_MD_INSTANTIATE_ENGINE)
#undef HAFF_MD_INSTANTIATE_ENGINE

}  // namespace haff::md
