# Collision rules: the viscoelastic restitution rule on its own and on the engine (unit).
haff_add_gtest(haff-test-rules
  SOURCES test_viscoelastic.cpp
  LIBS haff::md_core
  LABELS unit)
