# Image regression: renders a pipeline headless and compares it with a baseline that a person
# looked at. On failure the render and a difference image (x10) stay beside the test for review.
#   GRATIN     the gratin executable
#   PIPELINE   .gratin file
#   BASELINE   reference PNG or EXR
#   OUTPUT     where to write the render (its folder is created)
#   THRESHOLD  largest RMSE of any one channel that passes
#   MAX_OUTLIERS  most pixels that may differ by more than 0.25 in a channel (default 2: a
#              rasterizer may place an edge pixel differently; a block far off never passes)
#              Alternatives NAME_1.png, NAME_2.png ... beside BASELINE are valid pictures too.
#   ARGS       extra render arguments (optional, joined with "%%", so the whole call can itself be nested in a RunAndCheck test)
string(REPLACE "%%" ";" ARGS "${ARGS}")
get_filename_component(out_dir ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --output ${OUTPUT} ${ARGS}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("render: ${status}\n${out}${err}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "render failed with status ${status}")
endif()
string(REGEX REPLACE "\\.[^.]*$" "-diff.png" diff ${OUTPUT})
if(NOT DEFINED MAX_OUTLIERS)
    set(MAX_OUTLIERS 2)
endif()
# Several renderers may each have a valid picture (as VTK's baselines): NAME.png, then NAME_1.png,
# NAME_2.png ... beside it. The first that matches passes; otherwise the report of each is kept.
string(REGEX REPLACE "(\\.[^.]*)$" "_[0-9]*\\1" pattern ${BASELINE})
file(GLOB alternatives ${pattern})
list(SORT alternatives COMPARE NATURAL)
set(baselines ${BASELINE} ${alternatives})
foreach(baseline ${baselines})
    execute_process(COMMAND ${GRATIN} compare ${OUTPUT} ${baseline} --threshold ${THRESHOLD}
                            --max-outliers ${MAX_OUTLIERS} --diff ${diff} --diff-scale 10
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message("compare with ${baseline}: ${status}\n${out}${err}")
    if(status EQUAL 0)
        message("matches ${baseline}")
        return()
    endif()
    # 1 is "differs", 2 "could not compare": a negative test must not pass for the wrong reason.
    if(NOT status EQUAL 1)
        message(FATAL_ERROR "cannot compare ${OUTPUT} with ${baseline} (status ${status}): ${err}")
    endif()
endforeach()
list(LENGTH baselines count)
message(FATAL_ERROR "${OUTPUT} differs from ${BASELINE} (and its ${count} baseline(s) in all); "
                    "see ${diff}. If the new image is right, look at it, then run "
                    "Testing/update-baselines.sh")
