#pragma once
// The engine instantiations compiled once into haff_md (md/edmd/engine.cpp, and the windowed
// scheme's md/edmd/windows/engine.cpp): every rule of md/rules/rule_list.hpp with every thermostat
// of md/thermostats/thermostat_list.hpp, in 2D and 3D. Including this header instead of
// instantiating Engine in every translation unit keeps builds fast; a rule or thermostat outside
// the lists simply instantiates Engine itself.

#include "md/edmd/engine.hpp"
#include "md/rules/rule_list.hpp"
#include "md/thermostats/thermostat_list.hpp"

namespace haff::md {

// X(D, Rule, Thermostat) for every instance.
#define HAFF_MD_ENGINE_INSTANCE_DIMENSIONS(T, R, X) X(2, R, T<2>) X(3, R, T<3>)
#define HAFF_MD_ENGINE_INSTANCES_OF_RULE(R, X) HAFF_MD_THERMOSTATS(HAFF_MD_ENGINE_INSTANCE_DIMENSIONS, R, X)
#define HAFF_MD_ENGINE_INSTANCES(X) HAFF_MD_RULES(HAFF_MD_ENGINE_INSTANCES_OF_RULE, X)

#define HAFF_MD_EXTERN_ENGINE(D, R, T) extern template class Engine<D, R, T>;
HAFF_MD_ENGINE_INSTANCES(HAFF_MD_EXTERN_ENGINE)
#undef HAFF_MD_EXTERN_ENGINE

}  // namespace haff::md
