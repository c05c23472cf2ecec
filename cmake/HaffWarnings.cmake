# Project-wide compiler flags, applied through one interface target so that
# third-party code (found as imported targets, included as system headers) is unaffected.
add_library(haff_build_flags INTERFACE)
add_library(haff::build_flags ALIAS haff_build_flags)
target_compile_options(haff_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12 reports -Wrestrict false positives inside std::string assignment at -O2/-O3
# (GCC bug 105329); they are not about haff's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(haff_build_flags INTERFACE -Wno-restrict)
endif()
if(HAFF_WERROR)
  target_compile_options(haff_build_flags INTERFACE -Werror)
endif()
include(HaffInstructionSet)
if(HAFF_SANITIZE)
  target_compile_options(haff_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(haff_build_flags INTERFACE -fsanitize=address,undefined)
endif()
