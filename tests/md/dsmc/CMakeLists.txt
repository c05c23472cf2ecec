# DSMC solver (md/dsmc/): unit tests, and physics checks against exact results and kinetic theory.
haff_add_gtest(haff-test-dsmc
  SOURCES test_simulation.cpp test_config.cpp
  LIBS haff::md
  LABELS unit)
haff_add_gtest(haff-test-dsmc-physics
  SOURCES test_maxwell_model.cpp test_hard_spheres.cpp test_heated.cpp test_rough.cpp test_viscoelastic.cpp
  LIBS haff::md haff::theory GSL::gsl
  LABELS statistical)
# Mixtures: conservation, per-pair rates, checkpoints, and T1/T2 against theory::mixture (seconds).
haff_add_gtest(haff-test-dsmc-mixture
  SOURCES test_mixture.cpp
  LIBS haff::md haff::theory
  LABELS statistical)
haff_add_gtest(haff-test-dsmc-run
  SOURCES test_run.cpp
  LIBS haff::md
  LABELS statistical)
haff_add_gtest(haff-test-dsmc-shear
  SOURCES test_shear.cpp
  LIBS haff::md haff::theory
  LABELS statistical)
