# Output and persistence: the HDF5 wrapper, atomic files, checkpoints, the H5MD writer and reader,
# provenance, and the merging of partial ensembles.
target_sources(haff_md_io PRIVATE
  h5.cpp
  atomic_file.cpp
  file_guard.cpp
  system_error.cpp
  checkpoint.cpp
  results.cpp
  provenance.cpp
  h5md.cpp
  merge.cpp
  snapshot_file.cpp
  export_xyz.cpp
  export_gsd.cpp
  export_h5md.cpp
  frame_observables.cpp
)
