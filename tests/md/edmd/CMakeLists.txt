# The event-driven engine: calendar, prediction, the engine's exactness and invariants (unit), and
# its physics against kinetic theory with fixed seeds (statistical).
haff_add_gtest(haff-test-edmd
  SOURCES test_calendar.cpp test_predict.cpp test_engine.cpp
  LIBS haff::md_core
  LABELS unit)
haff_add_gtest(haff-test-edmd-physics
  SOURCES test_physics.cpp test_steady_state.cpp
  LIBS haff::md_core GSL::gsl
  LABELS statistical)
haff_add_subdirectories()
