# The documentation site (`make docs`) builds with warnings as errors: every page, link, figure and
# docstring of the Python API resolves.
if(NOT TARGET _haff)
  return()
endif()
add_test(NAME docs.site_builds
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${CMAKE_SOURCE_DIR}/scripts/docs.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/site)
set_tests_properties(docs.site_builds PROPERTIES LABELS app TIMEOUT 300)
