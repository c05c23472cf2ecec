target_sources(haff_validation PRIVATE
  check_kind.cpp
  helpers.cpp
  registry.cpp
  equilibrium.cpp
  cooling.cpp
  vacf.cpp
  heated.cpp
  instability.cpp
  structure.cpp
  viscoelastic.cpp
  rough.cpp
  mixture.cpp
)
