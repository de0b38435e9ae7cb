# Installs the build tree into an empty PREFIX (what the package tests build against): files
# left by an earlier install cannot hide a missing install rule.
#   BUILD_DIR  the build tree    PREFIX  where to install
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "cmake --install failed (${status}): ${err}")
endif()
