# haff_validation: scenarios, theory-versus-simulation checks and reports (namespace haff::validation).
add_library(haff_validation
  check.cpp
  tolerance.cpp
  estimators.cpp
  series.cpp
  scenario.cpp
  simulator.cpp
  theory_inputs.cpp
  finite_size.cpp
  figure.cpp
  suite.cpp
  solver_comparison.cpp
  report.cpp
  reference.cpp
  synthetic.cpp
)
add_library(haff::validation ALIAS haff_validation)
target_include_directories(haff_validation PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(haff_validation
  PUBLIC haff::md haff::theory nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
  PRIVATE haff::build_flags fmt::fmt GSL::gsl)
# Where `haff validate` finds its scenarios and plotting script by default.
target_compile_definitions(haff_validation PUBLIC HAFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
haff_add_subdirectories()
