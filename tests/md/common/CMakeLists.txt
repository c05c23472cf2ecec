# What both solvers share: the periodic box and the run marks.
haff_add_gtest(haff-test-common
  SOURCES test_box.cpp test_marks.cpp
  LIBS haff::md_core
  LABELS unit)
