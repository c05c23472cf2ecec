# The run driver: one realisation (equilibration, production, recorders), the ensemble over
# threads, checkpoints and resumption.
target_sources(haff_md_run PRIVATE
  plan.cpp
  realisation.cpp
  checkpoint.cpp
  ensemble.cpp
  output.cpp
  job.cpp
  memory_estimate.cpp
  state_check.cpp
)
