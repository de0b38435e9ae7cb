# Documentation/nodes.md is the output of `gratin nodes --markdown` over the built-in node types
# (ctest and the nodes-doc target drive this with cmake -P).
#   GRATIN    the gratin executable
#   PAGE      Documentation/nodes.md
#   SCRATCH   an empty directory, the home of the run (no user node path)
#   UPDATE    ON: write the page instead of comparing
file(MAKE_DIRECTORY ${SCRATCH})
set(ENV{HOME} ${SCRATCH})
set(ENV{XDG_CONFIG_HOME} ${SCRATCH})
set(ENV{GRATIN_NODE_PATH} "")
execute_process(COMMAND ${GRATIN} nodes --markdown RESULT_VARIABLE status OUTPUT_VARIABLE page
                ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gratin nodes --markdown failed (${status}): ${err}")
endif()
if(UPDATE)
    file(WRITE ${PAGE} "${page}")
    message(STATUS "wrote ${PAGE}")
    return()
endif()
file(READ ${PAGE} committed)
if(NOT committed STREQUAL page)
    file(WRITE ${SCRATCH}/nodes.md "${page}")
    message(FATAL_ERROR "${PAGE} differs from the registry (the generated page is "
                        "${SCRATCH}/nodes.md): run `cmake --build build --target nodes-doc`")
endif()
