# haff_validation: scenarios, theory-versus-simulation checks and reports (namespace haff::validation).
add_library(haff_validation
  check.cpp
  tolerance.cpp
  estimators.cpp
  series.cpp
  scenario.cpp
  simulator.cpp
  theory_inputs.cpp
  run_theory.cpp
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
haff_add_subdirectories()
