# The CLI end to end: the binary starts, lists its subcommands and names its version.
add_test(NAME app.help COMMAND haff --help)
set_tests_properties(app.help PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "run.*theory.*validate.*bench.*merge")
add_test(NAME app.version COMMAND haff --version)
set_tests_properties(app.version PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "haff [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)")
add_test(NAME app.unknown_subcommand_fails COMMAND haff no-such-command)
set_tests_properties(app.unknown_subcommand_fails PROPERTIES LABELS app WILL_FAIL TRUE)
add_test(NAME app.info_json COMMAND haff info --json)
set_tests_properties(app.info_json PROPERTIES LABELS app PASS_REGULAR_EXPRESSION "\"git_commit\"")

# `haff run` end to end (tests/app/*.py use Debian's Python with h5py).
# Every example configuration at a tiny size, read back with h5py.
add_test(NAME app.run_examples
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.py $<TARGET_FILE:haff>
                 ${CMAKE_SOURCE_DIR}/data/configs ${CMAKE_CURRENT_BINARY_DIR}/run_examples
                 ${CMAKE_SOURCE_DIR}/docs/output.md)
set_tests_properties(app.run_examples PROPERTIES LABELS app TIMEOUT 120)
# Interrupted (test hook, SIGINT, SIGTERM) and resumed runs reproduce the uninterrupted output.
add_test(NAME app.run_resume_equals_uninterrupted
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_resume.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/run_resume)
set_tests_properties(app.run_resume_equals_uninterrupted PROPERTIES LABELS app TIMEOUT 180)
# The same ensemble on 1 and 2 threads and, with MPI, on 2 ranks.
if(HAFF_HAVE_MPI)
  set(haff_mpiexec ${MPIEXEC_EXECUTABLE})
else()
  set(haff_mpiexec none)
endif()
add_test(NAME app.run_threads_and_ranks_agree
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_parallel.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/run_parallel ${haff_mpiexec})
set_tests_properties(app.run_threads_and_ranks_agree PROPERTIES LABELS app TIMEOUT 180 PROCESSORS 2)
if(HAFF_SANITIZE AND HAFF_HAVE_MPI)
  # Under mpirun, LeakSanitizer reports OpenMPI's own allocations that it never frees
  # (ompi_op_base_op_select, opal_argv_append_nosize: inside libmpi and libopen-pal, not haff).
  # Leak detection is off for this one test; every other ASan and UBSan check stays on.
  set_tests_properties(app.run_threads_and_ranks_agree PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
add_test(NAME app.run_bad_realisation_range
         COMMAND haff run ${CMAKE_SOURCE_DIR}/data/configs/free_cooling_quick.toml --realisations 4:2)
set_tests_properties(app.run_bad_realisation_range PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "--realisations.*is not a range a:b")
add_test(NAME app.run_resume_missing_checkpoint
         COMMAND haff run --resume ${CMAKE_CURRENT_BINARY_DIR}/no_such.checkpoint)
set_tests_properties(app.run_resume_missing_checkpoint PROPERTIES LABELS app
  PASS_REGULAR_EXPRESSION "no_such\\.checkpoint")

# The studies of `haff bench` (dt-study, dsmc-study) at a tiny scale: their JSON keys and grids.
add_test(NAME app.bench_studies
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench_studies.py $<TARGET_FILE:haff>)
set_tests_properties(app.bench_studies PROPERTIES LABELS app TIMEOUT 120)

# `haff bench engine` and `haff bench dsmc` through the run driver: scheme, rule parameters, errors.
add_test(NAME app.bench_run_driver
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench_run_driver.py $<TARGET_FILE:haff>)
set_tests_properties(app.bench_run_driver PROPERTIES LABELS app TIMEOUT 120)

# The fault-injection suite.
add_subdirectory(faults)

# Files other tools open: MDAnalysis's H5MD reader against h5py, frame by frame.
add_test(NAME app.h5md_mdanalysis
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/h5md_mdanalysis.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/h5md_mdanalysis)
set_tests_properties(app.h5md_mdanalysis PROPERTIES LABELS app TIMEOUT 120)
# A misspelt subcommand is named, with the nearest one.
add_test(NAME app.unknown_subcommand
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/unknown_subcommand.py $<TARGET_FILE:haff>)
set_tests_properties(app.unknown_subcommand PROPERTIES LABELS app TIMEOUT 60)
# `haff export` to extended XYZ, GSD and H5MD, read back by ASE, the gsd package and MDAnalysis.
add_test(NAME app.export_formats
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_formats.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/export_formats)
set_tests_properties(app.export_formats PROPERTIES LABELS app TIMEOUT 120)
# Every long-running command (run, validate, bench engine|thermostat|dt-study) reports progress.
add_test(NAME app.progress_on_stderr
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/progress_on_stderr.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/progress_on_stderr)
set_tests_properties(app.progress_on_stderr PROPERTIES LABELS app TIMEOUT 180)
