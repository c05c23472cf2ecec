# The instruction set haff's own code is compiled for (docs/engine.md, "Instruction set").
#
# By default the build machine's: -march=native (HAFF_MARCH picks another level, e.g. x86-64-v3
# for a cluster whose nodes all have AVX2). HAFF_PORTABLE=ON builds for the compiler's default
# target instead (baseline x86-64 on Debian), a binary for clusters of mixed machines.
#
# -ffp-contract=off at every level keeps every result bit for bit the same on every level: with
# FMA available the compiler would otherwise fuse a * b + c into one rounding, and trajectories
# part at round-off. (The math library picks its own FMA code paths at run time, whatever the
# build, so it does not depend on the level; GCC's vectoriser keeps the order of floating-point
# sums without -ffast-math, which haff never uses.) tests/regression/isa/ runs the same
# fixed-seed runs through code built at both levels and compares them bit for bit.
#
# Targets that must not depend on the level set the property HAFF_PORTABLE_LEVEL
# (haff_build_at_portable_level): theory/ (Eigen's packet width, 2 doubles with SSE2 and 8 with
# AVX-512, sets the order of its sums) and the portable half of the instruction-set test.
option(HAFF_PORTABLE "Build for the compiler's default target (any x86-64) instead of the build machine" OFF)
set(HAFF_MARCH "native" CACHE STRING "-march level of the default build (not used with HAFF_PORTABLE=ON)")
if(DEFINED HAFF_NATIVE)
  # The option of earlier versions (off by default): the default is now what it turned on.
  message(STATUS "HAFF_NATIVE is no longer an option: the default build uses the build machine's instruction set "
                 "(-march=${HAFF_MARCH}); -DHAFF_PORTABLE=ON builds a portable binary")
  unset(HAFF_NATIVE CACHE)
endif()

set(HAFF_MARCH_FLAG "")
if(NOT HAFF_PORTABLE)
  include(CheckCXXCompilerFlag)
  string(MAKE_C_IDENTIFIER "HAFF_MARCH_WORKS_${HAFF_MARCH}" march_works)
  check_cxx_compiler_flag(-march=${HAFF_MARCH} ${march_works})
  if(${march_works})
    set(HAFF_MARCH_FLAG -march=${HAFF_MARCH})
  else()
    message(WARNING "the compiler rejects -march=${HAFF_MARCH}: building for its default target (as HAFF_PORTABLE=ON)")
  endif()
endif()
# What `haff info` reports as the flag in use.
if(HAFF_MARCH_FLAG)
  set(HAFF_INSTRUCTION_SET_FLAG "${HAFF_MARCH_FLAG}")
else()
  set(HAFF_INSTRUCTION_SET_FLAG "portable")
endif()
message(STATUS "haff instruction set: ${HAFF_INSTRUCTION_SET_FLAG}, -ffp-contract=off")

target_compile_options(haff_build_flags INTERFACE -ffp-contract=off)
if(HAFF_MARCH_FLAG)
  target_compile_options(haff_build_flags INTERFACE
                         "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:HAFF_PORTABLE_LEVEL>>>:${HAFF_MARCH_FLAG}>")
endif()

# haff_build_at_portable_level(<target>...): compile the targets for the compiler's default
# target whatever the build's level.
function(haff_build_at_portable_level)
  foreach(target IN LISTS ARGN)
    set_property(TARGET ${target} PROPERTY HAFF_PORTABLE_LEVEL ON)
  endforeach()
endfunction()
