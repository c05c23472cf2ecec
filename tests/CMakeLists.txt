# Tests mirror the source tree. Labels: unit (fast, exact), statistical (fixed-seed physics with
# stated tolerances), validation (quick tier of the harness), app (the CLI end to end).
include(GoogleTest)

# haff_add_gtest(<name> SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
function(haff_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gtest haff::build_flags)
  # Tests read the source tree's scenarios, configurations and docs (the libraries know no source path).
  target_compile_definitions(${name} PRIVATE HAFF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

add_subdirectory(md)
add_subdirectory(theory)
add_subdirectory(validation)
add_subdirectory(app)
add_subdirectory(paper)
add_subdirectory(regression)
add_subdirectory(install)
add_subdirectory(python)
add_subdirectory(docs)
