# Ensemble statistics: mean and standard error over realisations (reproducible reduction), merging
# of partial ensembles, streaming accumulators, blocking for single long runs, the realisation pool.
target_sources(haff_md_core PRIVATE
  summary.cpp
  running.cpp
  ensemble_table.cpp
  blocking.cpp
  parallel.cpp
)
