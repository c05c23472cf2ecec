# Engine tests. Subfolders (tests/md/<area>/CMakeLists.txt) add their own test binaries.
haff_add_gtest(haff-test-md
  SOURCES test_box.cpp test_calendar.cpp test_predict.cpp test_init.cpp test_engine.cpp test_thermostats.cpp
          test_simulation.cpp test_marks.cpp
  LIBS haff::md
  LABELS unit)
haff_add_gtest(haff-test-md-physics
  SOURCES test_physics.cpp test_steady_state.cpp
  LIBS haff::md GSL::gsl
  LABELS statistical)
haff_add_subdirectories()
