# Tests of haff::md, one folder per source folder (tests/md/<area>/CMakeLists.txt adds its binaries).
haff_add_subdirectories()

# md/'s folders include each other without a cycle, and the solver core needs no config, io, run,
# TOML, JSON or HDF5 header (scripts/check_includes.py).
add_test(NAME md.include_layers COMMAND ${HAFF_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/check_includes.py ${CMAKE_SOURCE_DIR})
set_tests_properties(md.include_layers PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "no cycle")
