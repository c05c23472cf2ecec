# Configuration: loading, errors naming their keys, overrides, serialisation, examples, docs.
haff_add_gtest(haff-test-config
  SOURCES test_load.cpp test_errors.cpp test_serialise.cpp test_grid.cpp test_examples.cpp test_viscoelastic.cpp
    test_declared_keys.cpp test_work_estimate.cpp test_species.cpp
  LIBS haff::md)
target_compile_definitions(haff-test-config PRIVATE HAFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# `haff run --check` end to end: a valid file prints its resolved form, a bad one fails naming the key.
add_test(NAME app.run_check_prints_resolved_config
         COMMAND haff run ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_quick.toml --check --set production.r=0.7)
set_tests_properties(app.run_check_prints_resolved_config PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "\\[production\\]\nrule = \"constant\"\nr = 0\\.7\n")
add_test(NAME app.run_check_json
         COMMAND haff run ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_2d.toml --check --json)
set_tests_properties(app.run_check_json PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "\"system\": \\{\n +\"d\": 2")
add_test(NAME app.run_check_bad_value_fails
         COMMAND haff run ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_quick.toml --check --set production.r=1.3)
set_tests_properties(app.run_check_bad_value_fails PROPERTIES LABELS app WILL_FAIL TRUE)
add_test(NAME app.run_check_bad_value_names_key
         COMMAND haff run
                 ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_quick.toml --check --set production.r=1.3)
set_tests_properties(app.run_check_bad_value_names_key PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "production\\.r = 1\\.3 is outside \\(0, 1\\] \\(--set\\)")
