# The comparison of every image test (included by RenderAndCompare.cmake, CxxExample.cmake and
# PythonExample.cmake): OUTPUT against BASELINE and its alternatives NAME_1.png, NAME_2.png ...
# with GRATIN compare, THRESHOLD (largest RMSE of one channel) and MAX_OUTLIERS (default 2).
# Returns on the first match; fails when OUTPUT is missing, naming the difference image when it
# differs, or when a file cannot be compared.
if(NOT EXISTS ${OUTPUT})
    message(FATAL_ERROR "nothing was written to ${OUTPUT}")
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
        return()  # passed (include this file last)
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
