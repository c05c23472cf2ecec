# haff_md: the event-driven molecular dynamics engine (namespace haff::md).
# Each subfolder (init/, rules/, thermostats/, observers/, io/, config/, ...) adds its sources
# with target_sources(haff_md ...) in its own CMakeLists.txt.
add_library(haff_md
  box.cpp
  cells.cpp
  engine.cpp
  simulation.cpp
)
add_library(haff::md ALIAS haff_md)
target_include_directories(haff_md PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(haff_md haff_git_commit)
target_link_libraries(haff_md
  PUBLIC Random123::Random123 fmt::fmt Threads::Threads
  PRIVATE haff::build_flags)
haff_add_subdirectories()
