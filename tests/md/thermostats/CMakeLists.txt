# The thermostats' kicks, streams and checkpoints, on the engine.
haff_add_gtest(haff-test-thermostats
  SOURCES test_thermostats.cpp
  LIBS haff::md_core
  LABELS unit)
