# Fixed-seed runs whose results must stay bit for bit the same across refactorings
# (data/reference/regression/, written by the binary from before md/ was reorganised).
add_test(NAME regression.outputs_bit_for_bit
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.py $<TARGET_FILE:haff>
                 ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(regression.outputs_bit_for_bit PROPERTIES LABELS unit TIMEOUT 120)
haff_add_subdirectories()
