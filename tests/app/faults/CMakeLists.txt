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
haff_fault_test(signal_phases 240 ${CMAKE_CURRENT_BINARY_DIR}/signal_phases)
haff_fault_test(file_size_limit 240 ${CMAKE_CURRENT_BINARY_DIR}/file_size_limit)
haff_fault_test(not_regular_files 240 ${CMAKE_CURRENT_BINARY_DIR}/not_regular_files)
haff_fault_test(resume_paths 240 ${CMAKE_CURRENT_BINARY_DIR}/resume_paths)
haff_fault_test(plot_errors 240 ${CMAKE_CURRENT_BINARY_DIR}/plot_errors)
haff_fault_test(check_agrees 240 ${CMAKE_CURRENT_BINARY_DIR}/check_agrees)
haff_fault_test(memory_limits 240 ${CMAKE_CURRENT_BINARY_DIR}/memory_limits)
haff_fault_test(messages 240 ${CMAKE_CURRENT_BINARY_DIR}/messages)
