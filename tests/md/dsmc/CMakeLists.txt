# DSMC solver (md/dsmc/): unit tests, and physics checks against exact results and kinetic theory.
haff_add_gtest(haff-test-dsmc
  SOURCES test_simulation.cpp test_config.cpp
  LIBS haff::md
  LABELS unit)
haff_add_gtest(haff-test-dsmc-physics
  SOURCES test_maxwell_model.cpp test_hard_spheres.cpp test_heated.cpp test_rough.cpp test_viscoelastic.cpp
  LIBS haff::md haff::theory GSL::gsl
  LABELS statistical)
haff_add_gtest(haff-test-dsmc-run
  SOURCES test_run.cpp
  LIBS haff::md
  LABELS statistical)
haff_add_gtest(haff-test-dsmc-shear
  SOURCES test_shear.cpp
  LIBS haff::md haff::theory
  LABELS statistical)
