# The instruction-set test: the same fixed-seed runs of both event-driven schemes and of DSMC
# (probe.hpp) through code built at the build's level (haff-isa-probe-host, against the library's
# instances: the code `haff run` runs) and at the portable level (haff-isa-probe-portable, which
# compiles the engines and the few sources they need once more). Their dumps must be the same
# byte for byte (cmake/HaffInstructionSet.cmake says why they are).
set(probe_sources main.cpp cells.cpp windows.cpp dsmc.cpp)

add_executable(haff-isa-probe-host ${probe_sources})
target_include_directories(haff-isa-probe-host PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(haff-isa-probe-host PRIVATE haff::md_core haff::build_flags)

add_executable(haff-isa-probe-portable ${probe_sources}
  ${CMAKE_SOURCE_DIR}/md/common/box.cpp
  ${CMAKE_SOURCE_DIR}/md/edmd/cells.cpp
  ${CMAKE_SOURCE_DIR}/md/init/initial_state.cpp
  ${CMAKE_SOURCE_DIR}/md/init/placement.cpp
  ${CMAKE_SOURCE_DIR}/md/init/velocities.cpp)
target_include_directories(haff-isa-probe-portable PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(haff-isa-probe-portable PRIVATE HAFF_ISA_PROBE_OWN_INSTANCES)
target_link_libraries(haff-isa-probe-portable PRIVATE Random123::Random123 fmt::fmt Threads::Threads
                                                      haff::build_flags)
haff_build_at_portable_level(haff-isa-probe-portable)

add_test(NAME regression.instruction_sets_bit_for_bit
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_levels.py
                 $<TARGET_FILE:haff-isa-probe-host> $<TARGET_FILE:haff-isa-probe-portable> ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(regression.instruction_sets_bit_for_bit PROPERTIES LABELS unit TIMEOUT 120)
