# haff_theory_queries: the kinetic-theory predictions as JSON objects, one function per
# `haff theory` subcommand (namespace haff::theory::queries). The CLI prints them and the Python
# module returns them, so both give the same keys and the same numbers.
add_library(haff_theory_queries
  inputs.cpp
  steady.cpp
  a2.cpp
  ode.cpp
  vacf.cpp
  stability.cpp
  table.cpp
  structure.cpp
  rough.cpp
  viscoelastic.cpp
  mixture.cpp
  shear.cpp
)
add_library(haff::theory_queries ALIAS haff_theory_queries)
target_link_libraries(haff_theory_queries
  PUBLIC haff::theory nlohmann_json::nlohmann_json
  PRIVATE haff::build_flags)
