#pragma once
// The windowed engine's instantiations compiled once into haff_md (md/edmd/windows/engine.cpp), the
// same combinations as the cell engine's (md/edmd/instances.hpp).

#include "md/edmd/instances.hpp"
#include "md/edmd/windows/engine.hpp"

namespace haff::md::windows {

#define HAFF_MD_EXTERN_WINDOWS_ENGINE(D, R, T) extern template class Engine<D, R, T>;
HAFF_MD_ENGINE_INSTANCES(HAFF_MD_EXTERN_WINDOWS_ENGINE)
#undef HAFF_MD_EXTERN_WINDOWS_ENGINE

}  // namespace haff::md::windows
