# DSMC micro-benchmarks (random stream, impact sampling, candidate loop) in haff-bench.
target_sources(haff-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/micro_dsmc.cpp)

# haff-dsmc-study: the long runs behind docs/dsmc.md (not part of make bench; see study_table.sh).
add_executable(haff-dsmc-study study.cpp)
target_include_directories(haff-dsmc-study PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(haff-dsmc-study PRIVATE haff::md haff::theory CLI11::CLI11 nlohmann_json::nlohmann_json
                                              haff::build_flags)
