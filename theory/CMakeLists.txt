# haff_theory: kinetic theory of the homogeneous granular gas (namespace haff::theory).
# No dependency on md/: predictions are computed from parameters only.
add_library(haff_theory
  checks.cpp
  statics.cpp
  sonine.cpp
  second_sonine.cpp
  collision_frequency.cpp
  heating.cpp
  cooling.cpp
  temperature_model.cpp
  haff_law.cpp
  temperature_ode.cpp
  steady_state.cpp
  vacf.cpp
  transport.cpp
  stability.cpp
)
add_library(haff::theory ALIAS haff_theory)
target_include_directories(haff_theory PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(haff_theory
  PUBLIC fmt::fmt
  PRIVATE haff::build_flags GSL::gsl SUNDIALS::cvode Eigen3::Eigen)
haff_add_subdirectories()
