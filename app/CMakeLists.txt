# The one command-line tool, `haff`, with subcommands run, theory, validate, bench, merge, export, plot,
# info.
add_executable(haff
  main.cpp
  instruction_set.cpp
  commands/bench.cpp
  commands/bench_dsmc.cpp
  commands/bench_dsmc_study.cpp
  commands/bench_dt_study.cpp
  commands/bench_thermostat.cpp
  commands/export.cpp
  commands/info.cpp
  commands/merge.cpp
  commands/plot.cpp
  commands/run.cpp
  commands/run_simulation.cpp
  commands/run_ranks.cpp
  commands/run_signals.cpp
  commands/share_dir.cpp
  commands/subcommand_check.cpp
  commands/study_pipeline.cpp
  commands/theory.cpp
  commands/theory_common.cpp
  commands/theory_steady.cpp
  commands/theory_ode.cpp
  commands/theory_vacf.cpp
  commands/theory_a2.cpp
  commands/theory_stability.cpp
  commands/theory_table.cpp
  commands/theory_structure.cpp
  commands/theory_rough.cpp
  commands/theory_viscoelastic.cpp
  commands/theory_mixture.cpp
  commands/theory_shear.cpp
  commands/validate.cpp
)
add_dependencies(haff haff_git_commit)
target_compile_definitions(haff PRIVATE "HAFF_INSTRUCTION_SET_FLAG=\"${HAFF_INSTRUCTION_SET_FLAG}\"")
target_include_directories(haff PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(haff PRIVATE haff::validation haff::md haff::theory haff::theory_queries CLI11::CLI11 fmt::fmt
                                   nlohmann_json::nlohmann_json haff::build_flags)
if(HAFF_HAVE_MPI)
  target_compile_definitions(haff PRIVATE HAFF_HAVE_MPI=1)
  target_link_libraries(haff PRIVATE MPI::MPI_CXX)
endif()
