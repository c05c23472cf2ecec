#pragma once
// The engine instantiations compiled once into haff_md (md/edmd/engine.cpp). Including this header
// instead of instantiating Engine in every translation unit keeps builds fast; a new rule or
// thermostat outside this list simply instantiates Engine itself.

#include "md/edmd/engine.hpp"
#include "md/rules/constant_restitution.hpp"
#include "md/rules/tc_model.hpp"
#include "md/rules/viscoelastic.hpp"
#include "md/thermostats/none.hpp"
#include "md/thermostats/white_noise.hpp"
#include "md/thermostats/white_noise_poisson.hpp"

namespace haff::md {

#define HAFF_MD_ENGINE_INSTANCES(X)                   \
  X(2, ConstantRestitution, NoThermostat<2>)          \
  X(3, ConstantRestitution, NoThermostat<3>)          \
  X(2, TCModel, NoThermostat<2>)                      \
  X(3, TCModel, NoThermostat<3>)                      \
  X(2, ConstantRestitution, WhiteNoise<2>)            \
  X(3, ConstantRestitution, WhiteNoise<3>)            \
  X(2, TCModel, WhiteNoise<2>)                        \
  X(3, TCModel, WhiteNoise<3>)                        \
  X(2, ConstantRestitution, WhiteNoisePoisson<2>)     \
  X(3, ConstantRestitution, WhiteNoisePoisson<3>)     \
  X(2, TCModel, WhiteNoisePoisson<2>)                 \
  X(3, TCModel, WhiteNoisePoisson<3>)                 \
  X(2, ViscoelasticRestitution, NoThermostat<2>)      \
  X(3, ViscoelasticRestitution, NoThermostat<3>)      \
  X(2, ViscoelasticRestitution, WhiteNoise<2>)        \
  X(3, ViscoelasticRestitution, WhiteNoise<3>)        \
  X(2, ViscoelasticRestitution, WhiteNoisePoisson<2>) \
  X(3, ViscoelasticRestitution, WhiteNoisePoisson<3>)

#define HAFF_MD_EXTERN_ENGINE(D, R, T) extern template class Engine<D, R, T>;
HAFF_MD_ENGINE_INSTANCES(HAFF_MD_EXTERN_ENGINE)
#undef HAFF_MD_EXTERN_ENGINE

}  // namespace haff::md
