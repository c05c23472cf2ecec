# haff::md, the simulation library (namespace haff::md), as layered targets that follow the folders:
#   haff_md_core    common/, edmd/, dsmc/, rules/, thermostats/, observers/, init/, stats/: the two
#                   solvers and everything they call; compiles and links no HDF5, TOML or JSON
#   haff_md_config  config/: the TOML schema, loading, validation and serialisation
#   haff_md_io      io/: HDF5 and H5MD files, checkpoints, provenance, merging
#   haff_md_run     run/: the realisation and ensemble driver that joins them
# haff::md links all four. Each subfolder adds its sources to its layer in its own CMakeLists.txt;
# scripts/check_includes.py (ctest md.include_layers) keeps the folders' includes acyclic and the
# core free of the upper layers.
add_library(haff_md_core)
add_library(haff::md_core ALIAS haff_md_core)
target_include_directories(haff_md_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(haff_md_core haff_git_commit)
target_link_libraries(haff_md_core
  PUBLIC Random123::Random123 fmt::fmt Threads::Threads
  PRIVATE haff::build_flags)

add_library(haff_md_config)
add_library(haff::md_config ALIAS haff_md_config)
target_link_libraries(haff_md_config
  PUBLIC haff_md_core
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json haff::build_flags)

add_library(haff_md_io)
add_library(haff::md_io ALIAS haff_md_io)
target_link_libraries(haff_md_io
  PUBLIC haff_md_config hdf5::hdf5
  PRIVATE haff::build_flags)

add_library(haff_md_run)
add_library(haff::md_run ALIAS haff_md_run)
target_link_libraries(haff_md_run
  PUBLIC haff_md_io nlohmann_json::nlohmann_json
  PRIVATE haff::build_flags)

add_library(haff_md INTERFACE)
add_library(haff::md ALIAS haff_md)
target_link_libraries(haff_md INTERFACE haff_md_run)

haff_add_subdirectories()
