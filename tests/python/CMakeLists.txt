# The Python module haff (python/) under pytest, and the quickstart notebook executed headless.
# Both import the module from the build tree (PYTHONPATH=build/python) and run Debian's
# interpreter (HAFF_PYTHON). A pytest run that collects no test exits with 5, which ctest counts
# as a failure like any other non-zero status.
if(NOT TARGET _haff)
  return()
endif()
set(haff_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "HAFF_EXE=$<TARGET_FILE:haff>"
                    "HAFF_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME python.pytest
         COMMAND ${HAFF_PYTHON} -m pytest -p no:cacheprovider -q -rfE ${CMAKE_CURRENT_SOURCE_DIR}
                 --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest)
set_tests_properties(python.pytest PROPERTIES LABELS app TIMEOUT 300 PROCESSORS 2
                     ENVIRONMENT "${haff_python_env}")

# paper/notebooks/quickstart.ipynb, every cell executed by nbconvert; any cell error fails it.
add_test(NAME python.notebook_quickstart
         COMMAND ${HAFF_PYTHON} -m nbconvert --to notebook --execute
                 --ExecutePreprocessor.timeout=300 --ExecutePreprocessor.kernel_name=python3
                 --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks
                 ${CMAKE_SOURCE_DIR}/paper/notebooks/quickstart.ipynb)
set_tests_properties(python.notebook_quickstart PROPERTIES LABELS app TIMEOUT 300
                     ENVIRONMENT "${haff_python_env};MPLBACKEND=Agg;HAFF_NOTEBOOK_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/notebooks")

# `pip install --no-build-isolation .` offline into a fresh virtual environment with the system's
# packages, packaging the extension of this build tree (setup.py, HAFF_BUILD_DIR).
add_test(NAME python.pip_install
         COMMAND ${HAFF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/pip_install $<TARGET_FILE:haff>)
set_tests_properties(python.pip_install PROPERTIES LABELS app TIMEOUT 300)
