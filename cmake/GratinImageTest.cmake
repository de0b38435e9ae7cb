# gratin_add_image_test(NAME name PIPELINE p.gratin BASELINE b.png|b.exr
#                       [NODE node] [PORT port] [SIZE WxH] [FRAME f] [SET node.param=value ...]
#                       [RMSE t] [MAX t] [MEAN t] [MAX_OUTLIERS n] [MASK mask.png])
# An image regression test of a user's own pipeline: ctest renders it headless with gratin,
# compares it with the baseline (a picture someone looked at), and on failure leaves the render
# and a difference image (x10) in the build tree, naming both in the failure message.
# Thresholds as `gratin compare`: RMSE of the worst channel (default 0.005), the largest
# difference, the worst channel's mean difference, the pixels off by more than 0.25 (default 2),
# a mask of the pixels compared (its red channel not black).
# New or changed baselines: look at the render, then promote it, either for one run
#   GRATIN_PROMOTE_BASELINES=1 ctest -R name
# or for every run while configured with -DGRATIN_PROMOTE_BASELINES=ON: the test then copies
# its render over the baseline and passes.
option(GRATIN_PROMOTE_BASELINES "gratin_add_image_test() copies its renders over the baselines" OFF)
set(_gratin_image_test_script ${CMAKE_CURRENT_LIST_DIR}/GratinImageTestRun.cmake)

function(gratin_add_image_test)
    cmake_parse_arguments(T "" "NAME;PIPELINE;BASELINE;NODE;PORT;SIZE;FRAME;RMSE;MAX;MEAN;MAX_OUTLIERS;MASK"
                          "SET" ${ARGN})
    foreach(required NAME PIPELINE BASELINE)
        if(NOT T_${required})
            message(FATAL_ERROR "gratin_add_image_test: ${required} is required")
        endif()
    endforeach()
    if(T_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "gratin_add_image_test(${T_NAME}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
    endif()
    if(NOT GRATIN_EXECUTABLE)
        message(FATAL_ERROR "gratin_add_image_test: GRATIN_EXECUTABLE is not set (find_package(Gratin))")
    endif()
    get_filename_component(pipeline ${T_PIPELINE} ABSOLUTE)
    get_filename_component(baseline ${T_BASELINE} ABSOLUTE)
    get_filename_component(extension ${baseline} LAST_EXT)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/gratin-image-tests/${T_NAME})
    set(render_args "")
    foreach(option NODE PORT SIZE FRAME)
        string(TOLOWER ${option} flag)
        if(NOT "${T_${option}}" STREQUAL "")  # 0 is a value (FRAME 0)
            list(APPEND render_args --${flag} ${T_${option}})
        endif()
    endforeach()
    foreach(assignment ${T_SET})
        list(APPEND render_args --set ${assignment})
    endforeach()
    set(compare_args --threshold 0.005 --max-outliers 2)
    # 0 is a threshold too (an exact test): only an absent option takes the default.
    if(NOT "${T_RMSE}" STREQUAL "")
        list(APPEND compare_args --threshold ${T_RMSE})
    endif()
    if(NOT "${T_MAX_OUTLIERS}" STREQUAL "")
        list(APPEND compare_args --max-outliers ${T_MAX_OUTLIERS})
    endif()
    foreach(option MAX MEAN)
        string(TOLOWER ${option} flag)
        if(NOT "${T_${option}}" STREQUAL "")
            list(APPEND compare_args --${flag} ${T_${option}})
        endif()
    endforeach()
    if(NOT "${T_MASK}" STREQUAL "")
        get_filename_component(mask ${T_MASK} ABSOLUTE)
        list(APPEND compare_args --mask ${mask})
    endif()
    list(JOIN render_args "@@" render_args)
    list(JOIN compare_args "@@" compare_args)
    add_test(NAME ${T_NAME}
             COMMAND ${CMAKE_COMMAND} -DGRATIN=${GRATIN_EXECUTABLE} -DNAME=${T_NAME}
                     -DPIPELINE=${pipeline} -DBASELINE=${baseline}
                     -DOUTPUT=${out}${extension} -DDIFF=${out}-diff${extension}
                     "-DRENDER_ARGS=${render_args}" "-DCOMPARE_ARGS=${compare_args}"
                     -DPROMOTE=${GRATIN_PROMOTE_BASELINES} -P ${_gratin_image_test_script})
    set_tests_properties(${T_NAME} PROPERTIES LABELS gratin-image TIMEOUT 300)
endfunction()
