# The same pipeline, size and frame give bit-identical images in separate processes.
#   GRATIN, PIPELINES (a list), DIR (scratch)
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
foreach(pipeline ${PIPELINES})
    get_filename_component(name ${pipeline} NAME_WE)
    foreach(run 1 2)
        execute_process(COMMAND ${GRATIN} render ${pipeline} --output ${DIR}/${name}-${run}.exr
                        RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
        if(NOT status EQUAL 0)
            message(FATAL_ERROR "render ${run} of ${name} failed (${status}): ${err}")
        endif()
    endforeach()
    execute_process(COMMAND ${GRATIN} compare ${DIR}/${name}-1.exr ${DIR}/${name}-2.exr
                            --threshold 0 --max-outliers 0
                    RESULT_VARIABLE status OUTPUT_VARIABLE out)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${name}: two processes rendered different images:\n${out}")
    endif()
    message("${name}: identical in two processes")
endforeach()
