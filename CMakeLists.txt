cmake_minimum_required(VERSION 3.25)
project(haff VERSION 0.1.0 DESCRIPTION "Verification-focused granular-gas simulation and kinetic theory" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also link into the Python extension module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(HAFF_WERROR "Treat compiler warnings as errors" ON)
option(HAFF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(HAFF_MPI "AUTO" CACHE STRING "Build the MPI ensemble runner: ON, OFF or AUTO (when found)")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(HaffWarnings)
include(HaffDependencies)
include(HaffVersion)
include(HaffSubdirectories)
include(HaffShare)

enable_testing()

add_subdirectory(md)
add_subdirectory(theory)
add_subdirectory(validation)
add_subdirectory(app)
add_subdirectory(python)
add_subdirectory(tests)
add_subdirectory(bench)

include(HaffInstall)
