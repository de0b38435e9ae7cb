# The Python bindings under pytest, from the build tree (PYTHONPATH=build/python), with
# Debian's /usr/bin/python3 (the one the module is built for).
add_test(NAME python.pytest
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS "gl;python" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GRATIN_EXAMPLES_DIR=${CMAKE_SOURCE_DIR}/Examples")
