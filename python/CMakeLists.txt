# The Python module `haff`: the compiled extension haff._haff (pybind11, bindings/) inside the
# pure-Python package haff/. Both land in ${CMAKE_BINARY_DIR}/python/haff, so that
# PYTHONPATH=build/python imports the module from the build tree; `cmake --install` puts the
# package under HAFF_PYTHON_INSTALL_DIR of the prefix.
option(HAFF_PYTHON_MODULE "Build the Python module haff (pybind11)" ON)
if(NOT HAFF_PYTHON_MODULE)
  return()
endif()

# The interpreter the module is built for is the one the tests run (HAFF_PYTHON, Debian's).
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${HAFF_PYTHON})
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  haff_missing("pybind11 (for the Python module; -DHAFF_PYTHON_MODULE=OFF builds without it)"
               "pybind11-dev python3-pybind11 python3-dev")
endif()

set(HAFF_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/haff)
# Debian's layout (dist-packages, found by /usr/bin/python3 under /usr and /usr/local).
set(HAFF_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package haff, relative to the prefix")

pybind11_add_module(_haff
  bindings/module.cpp
  bindings/config.cpp
  bindings/result.cpp
  bindings/run.cpp
  bindings/theory.cpp
  bindings/validate.cpp
)
target_include_directories(_haff PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(_haff PRIVATE haff::validation haff::md haff::theory haff::theory_queries
                                    nlohmann_json::nlohmann_json fmt::fmt haff::build_flags)
set_target_properties(_haff PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HAFF_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied next to the extension whenever it changes.
set(haff_python_sources __init__.py _names.py _toml.py _progress.py _share.py config.py result.py theory.py plot.py
                         validation.py py.typed)
set(haff_python_copies)
foreach(f IN LISTS haff_python_sources)
  add_custom_command(OUTPUT ${HAFF_PYTHON_PACKAGE_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/haff/${f} ${HAFF_PYTHON_PACKAGE_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/haff/${f})
  list(APPEND haff_python_copies ${HAFF_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(haff_python_package ALL DEPENDS ${haff_python_copies})
add_dependencies(_haff haff_python_package)

install(TARGETS _haff LIBRARY DESTINATION ${HAFF_PYTHON_INSTALL_DIR}/haff)
list(TRANSFORM haff_python_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/haff/)
install(FILES ${haff_python_sources} DESTINATION ${HAFF_PYTHON_INSTALL_DIR}/haff)
