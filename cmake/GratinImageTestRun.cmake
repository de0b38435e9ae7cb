# What ctest runs for gratin_add_image_test() (GratinImageTest.cmake): render, then compare or
# promote. GRATIN, NAME, PIPELINE, BASELINE, OUTPUT, DIFF, RENDER_ARGS and COMPARE_ARGS (joined
# with "@@"), PROMOTE.
string(REPLACE "@@" ";" RENDER_ARGS "${RENDER_ARGS}")
string(REPLACE "@@" ";" COMPARE_ARGS "${COMPARE_ARGS}")
get_filename_component(out_dir ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
file(REMOVE ${OUTPUT} ${DIFF})
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --output ${OUTPUT} ${RENDER_ARGS}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NAME}: the render failed (exit ${status}):\n${out}${err}")
endif()
if(PROMOTE OR "$ENV{GRATIN_PROMOTE_BASELINES}")
    get_filename_component(baseline_dir ${BASELINE} DIRECTORY)
    file(MAKE_DIRECTORY ${baseline_dir})
    file(COPY_FILE ${OUTPUT} ${BASELINE})
    message("${NAME}: promoted ${OUTPUT} to the baseline ${BASELINE}: look at it before you "
            "commit it")
    return()
endif()
if(NOT EXISTS ${BASELINE})
    message(FATAL_ERROR "${NAME}: no baseline ${BASELINE}\n  render: ${OUTPUT}\nLook at the "
            "render; if it is right, promote it: GRATIN_PROMOTE_BASELINES=1 ctest -R ${NAME}")
endif()
execute_process(COMMAND ${GRATIN} compare ${OUTPUT} ${BASELINE} ${COMPARE_ARGS} --diff ${DIFF}
                        --diff-scale 10
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(status EQUAL 1)
    message(FATAL_ERROR "${NAME}: the render differs from its baseline\n${out}"
            "  render:     ${OUTPUT}\n  difference: ${DIFF} (x10)\n  baseline:   ${BASELINE}\n"
            "If the render is the right one, promote it: GRATIN_PROMOTE_BASELINES=1 ctest -R ${NAME}")
elseif(NOT status EQUAL 0)
    message(FATAL_ERROR "${NAME}: cannot compare (exit ${status}): ${out}${err}")
endif()
