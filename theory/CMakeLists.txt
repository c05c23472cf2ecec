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
if(HAFF_NATIVE)
  # With AVX-512 (-march=native on this machine class) GCC 12 reports a maybe-uninitialized
  # register inside Eigen's Householder reflections (_mm512_extractf64x4_pd, an intrinsic whose
  # pass-through operand is unused): a false positive in library code that -Werror turns into a
  # failed build. Only the file that runs Eigen's eigen-solver is exempted.
  set_source_files_properties(stability.cpp structure.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
