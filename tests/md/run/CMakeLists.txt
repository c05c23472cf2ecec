# The run driver: one realisation, the ensemble over threads, checkpoints, resumption, output.
haff_add_gtest(haff-test-run
  SOURCES test_realisation.cpp test_ensemble.cpp test_state_check.cpp test_viscoelastic_run.cpp
  LIBS haff::md)
