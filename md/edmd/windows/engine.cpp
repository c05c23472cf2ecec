#include "md/edmd/windows/instances.hpp"

namespace haff::md::windows {

#define HAFF_MD_INSTANTIATE_WINDOWS_ENGINE(D, R, T) template class Engine<D, R, T>;
HAFF_MD_ENGINE_INSTANCES(HAFF_MD_INSTANTIATE_WINDOWS_ENGINE)
#undef HAFF_MD_INSTANTIATE_WINDOWS_ENGINE

}  // namespace haff::md::windows
