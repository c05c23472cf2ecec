# Collision rules (md/rules/): the rough-sphere collision map and its invariants in both engines,
# and the viscoelastic restitution rule on its own and on the engine.
haff_add_gtest(haff-test-rules
  SOURCES test_rough_spheres.cpp test_viscoelastic.cpp
  LIBS haff::md_core
  LABELS unit)
# Against kinetic theory with fixed seeds (a few seconds).
haff_add_gtest(haff-test-rules-physics
  SOURCES test_rough_physics.cpp
  LIBS haff::md_core
  LABELS statistical)
