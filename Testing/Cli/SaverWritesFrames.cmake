# The saver example, copied into the build tree (it writes beside the pipeline): rendering
# frames 2-4 writes waves-02.png .. waves-04.png, each equal to the render of that frame.
#   GRATIN, PIPELINE, DIR
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
file(COPY ${PIPELINE} DESTINATION ${DIR})
get_filename_component(name ${PIPELINE} NAME)
execute_process(COMMAND ${GRATIN} render ${DIR}/${name} --frames 2-4 --output "${DIR}/render-##.png"
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "render failed (${status}): ${err}")
endif()
foreach(frame 02 03 04)
    execute_process(COMMAND ${GRATIN} compare ${DIR}/waves-${frame}.png ${DIR}/render-${frame}.png --threshold 0
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "frame ${frame}: the saved file and the render differ or are missing: ${out}${err}")
    endif()
endforeach()
