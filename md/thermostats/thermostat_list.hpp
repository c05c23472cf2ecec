#pragma once
// The thermostats a run configuration can choose (`thermostat.kind`, by each thermostat's `name`).
// This list drives the configuration's names (md/config/config.hpp), the dispatch from a
// configuration to the solver's types (md/run/engine_types.hpp) and the explicit engine and DSMC
// instances (md/edmd/instances.hpp, md/dsmc/instances.hpp). A new thermostat is its header, one
// line here, and its test (docs/engine.md, "Adding a collision rule or a thermostat").

#include "md/common/type_list.hpp"
#include "md/thermostats/none.hpp"
#include "md/thermostats/thermostat.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"

namespace haff::md {

// X(Thermostat, ...) for every thermostat template (Thermostat<D>); extra arguments pass through.
#define HAFF_MD_THERMOSTATS(X, ...) \
  X(NoThermostat, __VA_ARGS__)      \
  X(WhiteNoise, __VA_ARGS__)        \
  X(WhiteNoisePoisson, __VA_ARGS__)

#define HAFF_MD_LIST_ITEM(T, D) , T<D>
template <int D>
using Thermostats = DropLeadingVoid<TypeList<void HAFF_MD_THERMOSTATS(HAFF_MD_LIST_ITEM, D)>>::type;
#undef HAFF_MD_LIST_ITEM

// A thermostat chosen at run time (the configuration's `thermostat.kind`); the names do not depend
// on the dimension.
using ThermostatId = TypeId<Thermostats<3>>;

}  // namespace haff::md
