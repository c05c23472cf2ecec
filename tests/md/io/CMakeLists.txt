# Output: the HDF5 wrapper, atomic files, checkpoints, the H5MD writer and reader, merging.
haff_add_gtest(haff-test-io
  SOURCES test_h5.cpp test_atomic.cpp test_file_guard.cpp test_checkpoint.cpp test_h5md.cpp
  LIBS haff::md hdf5::hdf5)

# Stand-in for the engine: writes a result file with synthetic values through the H5MD writer.
add_executable(haff-write-synthetic write_synthetic.cpp)
target_include_directories(haff-write-synthetic PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(haff-write-synthetic PRIVATE haff::md haff::build_flags)

# The layout as another program sees it: h5py reads files written by the writer and by `haff merge`.
add_test(NAME io.h5md_layout_h5py
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_h5md_layout.py
                 $<TARGET_FILE:haff-write-synthetic> $<TARGET_FILE:haff> ${CMAKE_CURRENT_BINARY_DIR}/h5md_layout
                 ${CMAKE_SOURCE_DIR}/docs/output.md)
set_tests_properties(io.h5md_layout_h5py PROPERTIES LABELS "unit;app" TIMEOUT 120)
