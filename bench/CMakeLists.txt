# haff-bench: Google Benchmark micro-benchmarks of the engine's building blocks.
# End-to-end throughput benchmarks are `haff bench ...` subcommands, driven by scripts/bench.sh.
add_executable(haff-bench
  micro_box.cpp
  micro_calendar.cpp
  micro_crossing.cpp
  micro_layout.cpp
  micro_memory.cpp
  micro_predict.cpp
  micro_velocity_field.cpp
  micro_viscoelastic.cpp
)
target_include_directories(haff-bench PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(haff-bench PRIVATE haff::md benchmark::benchmark_main benchmark::benchmark haff::build_flags)
haff_add_subdirectories()
