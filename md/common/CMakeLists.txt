# What both solvers use: box, vectors, views, run marks, stop conditions, counters, state arrays,
# random streams.
target_sources(haff_md_core PRIVATE box.cpp)
