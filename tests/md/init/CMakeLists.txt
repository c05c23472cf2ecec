# Initial placement and velocity draws.
haff_add_gtest(haff-test-init
  SOURCES test_init.cpp
  LIBS haff::md_core
  LABELS unit)
