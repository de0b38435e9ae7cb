# The Python module `gratin` (pybind11 + numpy) over gratin::Pipeline. Built against Debian's
# /usr/bin/python3, never a python3 that comes first on PATH (a pyenv shim): its headers and
# its numpy would not be the ones the module runs with. Usable from the build tree
# (PYTHONPATH=build/python) and installed with the package.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(GRATIN_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/gratin)
pybind11_add_module(gratin-python GratinModule.cpp)
target_link_libraries(gratin-python PRIVATE Gratin::Nodes)
# Where Debian's Python looks under a prefix (/usr/local/lib/python3.11/dist-packages); for
# another prefix, PYTHONPATH names it. The tests of the installed package use it too.
set(GRATIN_PYTHON_SITE_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE INTERNAL "The installed module's folder, relative to the prefix")
# The installed module finds the Gratin libraries from where it lies.
file(RELATIVE_PATH module_to_libraries /${GRATIN_PYTHON_SITE_DIR}/gratin /${CMAKE_INSTALL_LIBDIR})
set_target_properties(gratin-python PROPERTIES
    OUTPUT_NAME _gratin
    LIBRARY_OUTPUT_DIRECTORY ${GRATIN_PYTHON_DIR}
    INSTALL_RPATH "$ORIGIN/${module_to_libraries}")
add_dependencies(gratin-python gratin-filters)
configure_file(gratin/__init__.py ${GRATIN_PYTHON_DIR}/__init__.py COPYONLY)
install(TARGETS gratin-python LIBRARY DESTINATION ${GRATIN_PYTHON_SITE_DIR}/gratin)
install(FILES gratin/__init__.py DESTINATION ${GRATIN_PYTHON_SITE_DIR}/gratin)
