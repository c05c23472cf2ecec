haff_add_gtest(haff-test-validation
  SOURCES test_check.cpp test_tolerance.cpp test_estimators.cpp test_scenarios.cpp test_solver_comparison.cpp
          test_viscoelastic_checks.cpp
  LIBS haff::validation)
# Calibration of the estimators and the whole pipeline on synthetic ensembles (fixed seeds).
haff_add_gtest(haff-test-validation-statistical
  SOURCES test_calibration.cpp test_pipeline.cpp
  LIBS haff::validation GSL::gsl
  LABELS statistical)

# The quick tier, as `make test` runs it (label validation): every scenario this build can run is
# simulated (about 2 minutes on 2 cores); the test fails when a check fails (haff validate's exit
# status). Its report is what the browser test renders and what the regression test compares.
add_test(NAME validation.quick
         COMMAND haff validate --tier quick --threads 2 --report ${CMAKE_BINARY_DIR}/validation-quick -q)
set_tests_properties(validation.quick PROPERTIES LABELS validation TIMEOUT 600 FIXTURES_SETUP validation_quick)

# The statistical regression test: the quick tier's measurements against data/reference/quick.json
# (label statistical). Skipped, saying so, while no reference has been generated (docs/validation.md).
add_test(NAME validation.regression_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_reference.sh $<TARGET_FILE:haff>
                 ${CMAKE_BINARY_DIR}/validation-quick/summary.json ${CMAKE_SOURCE_DIR}/data/reference/quick.json)
set_tests_properties(validation.regression_quick PROPERTIES LABELS statistical FIXTURES_REQUIRED validation_quick
                     SKIP_RETURN_CODE 77)

# The exit status is non-zero when a check fails (a synthetic run with an injected error).
add_test(NAME validation.failing_check_fails
         COMMAND haff validate --tier quick --simulator synthetic --synthetic-bias vacf_rate=0.3 --only free_cooling_3d
                 --no-plots -q --report ${CMAKE_BINARY_DIR}/validation-failing)
set_tests_properties(validation.failing_check_fails PROPERTIES LABELS validation WILL_FAIL TRUE)

# The quick tier's report renders in a real browser (Debian's chromium, headless) with its figures
# decoded; skipped, saying so, where chromium is not installed.
add_test(NAME validation.report_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_report_in_browser.sh ${CMAKE_BINARY_DIR}/validation-quick
                 ${CMAKE_BINARY_DIR}/validation-browser)
set_tests_properties(validation.report_in_browser PROPERTIES LABELS validation TIMEOUT 300 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED validation_quick)
haff_add_subdirectories()
