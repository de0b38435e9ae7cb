# The installable package end to end: build Examples/plugin against the installed Gratin
# (PREFIX, made by the package.install test) with find_package(Gratin), load it through
# GRATIN_NODE_PATH into the installed gratin, and check its image against the same computation
# as a generic node.
#   PREFIX (the installed Gratin), SOURCE_DIR, WORK (scratch folder), GRATIN (the in-tree tool)
file(REMOVE_RECURSE ${WORK})
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}${err}")
    endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/Examples/plugin -B ${WORK}/plugin -G Ninja
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
run(${CMAKE_COMMAND} --build ${WORK}/plugin)
run(${CMAKE_COMMAND} -E env GRATIN_NODE_PATH=${WORK}/plugin ${PREFIX}/bin/gratin nodes)
run(${CMAKE_COMMAND} -E env GRATIN_NODE_PATH=${WORK}/plugin
    ${PREFIX}/bin/gratin render ${SOURCE_DIR}/Examples/plugin/vignette.gratin --output ${WORK}/plugin.exr)
run(${GRATIN} render ${SOURCE_DIR}/Testing/Data/vignette-reference.gratin --output ${WORK}/reference.exr)
execute_process(COMMAND ${GRATIN} compare ${WORK}/plugin.exr ${WORK}/reference.exr --threshold 0
                RESULT_VARIABLE status OUTPUT_VARIABLE out)
message("${out}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "the plugin's image differs from the reference")
endif()
# Without the plugin on the path, the pipeline names the missing type.
execute_process(COMMAND ${PREFIX}/bin/gratin render ${SOURCE_DIR}/Examples/plugin/vignette.gratin
                        --output ${WORK}/none.png
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "unknown node type 'example.vignette'")
    message(FATAL_ERROR "expected an unknown-type error without the plugin, got ${status}: ${err}")
endif()
