# Contract tests: typed tests that run on every solver instance (rules x thermostats, EDMD and
# DSMC) and check what every implementation must keep.
haff_add_gtest(haff-test-contracts
  SOURCES test_solver_contracts.cpp test_scheme_agreement.cpp
  LIBS haff::md
  LABELS unit)
