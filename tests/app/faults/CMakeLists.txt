# The fault-injection suite (label `faults`, part of `make test`): bad sizes, paths and command
# lines, concurrent runs, damaged checkpoints, a full disk, inelastic collapse under the TC model,
# and kill -9 at random moments. Each test is a Python script using Debian's h5py.
set(haff_faults ${CMAKE_CURRENT_SOURCE_DIR})
set(haff_quick_config ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_quick.toml)

function(haff_fault_test name timeout)
  add_test(NAME app.faults.${name}
           COMMAND ${HAFF_PYTHON} ${haff_faults}/${name}.py $<TARGET_FILE:haff> ${ARGN})
  set_tests_properties(app.faults.${name} PROPERTIES LABELS "app;faults" TIMEOUT ${timeout} SKIP_RETURN_CODE 77)
endfunction()

haff_fault_test(cli_errors 120 ${haff_quick_config} ${CMAKE_CURRENT_BINARY_DIR}/cli_errors)
haff_fault_test(output_paths 240 ${CMAKE_CURRENT_BINARY_DIR}/output_paths)
haff_fault_test(huge_sizes 240 ${haff_quick_config} ${CMAKE_CURRENT_BINARY_DIR}/huge_sizes)
haff_fault_test(concurrent_runs 300 ${CMAKE_CURRENT_BINARY_DIR}/concurrent_runs)
haff_fault_test(corrupt_checkpoint 240 ${CMAKE_CURRENT_BINARY_DIR}/corrupt_checkpoint)
haff_fault_test(disk_full 240 ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
haff_fault_test(tc_collapse 120 ${CMAKE_CURRENT_BINARY_DIR}/tc_collapse)
haff_fault_test(kill_loop 300 ${CMAKE_CURRENT_BINARY_DIR}/kill_loop)
