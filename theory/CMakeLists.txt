# haff_theory: kinetic theory of the homogeneous granular gas (namespace haff::theory).
# No dependency on md/: predictions are computed from parameters only.
add_library(haff_theory
  preconditions.cpp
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
  structure.cpp
  rough_spheres.cpp
  rough_sonine_rates.cpp
  viscoelastic.cpp
  mixture.cpp
  mixture_sonine_rates.cpp
  shear.cpp
)
add_library(haff::theory ALIAS haff_theory)
target_include_directories(haff_theory PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_link_libraries(haff_theory
  PUBLIC fmt::fmt
  PRIVATE haff::build_flags GSL::gsl SUNDIALS::cvode Eigen3::Eigen)
haff_add_subdirectories()
# Theory is built at the portable level whatever the build's: Eigen's packet width (2 doubles with
# SSE2, 8 with AVX-512) sets the order of its sums, and theory/ is not where the time goes
# (cmake/HaffInstructionSet.cmake).
haff_build_at_portable_level(haff_theory haff_theory_queries)
