# The installable package: `cmake --install` into a fresh prefix, a downstream project built
# against it with find_package(haff), run, and its output compared with the installed CLI's.
add_test(NAME install.downstream_project
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/downstream ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND})
set_tests_properties(install.downstream_project PROPERTIES LABELS app TIMEOUT 300)
