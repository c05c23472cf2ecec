# DSMC micro-benchmarks (random stream, impact sampling, candidate loop) in haff-bench. The long
# DSMC studies behind docs/dsmc.md are `haff bench dsmc-study` (scripts/dsmc_study.sh runs them).
target_sources(haff-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/micro_dsmc.cpp)
