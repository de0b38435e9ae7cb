# A user's own image tests: Examples/image-tests built out of tree against the installed package
# (PREFIX), run by its own ctest: one test passes, one (a changed parameter) fails and names its
# render and difference image; promoting a baseline makes the failing one pass.
#   PREFIX, SOURCE_DIR, WORK (scratch folder)
file(REMOVE_RECURSE ${WORK})
file(COPY ${SOURCE_DIR}/Examples/image-tests/ DESTINATION ${WORK}/src)

function(run expected)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if((expected STREQUAL "pass" AND NOT status EQUAL 0) OR
       (expected STREQUAL "fail" AND status EQUAL 0))
        message(FATAL_ERROR "expected to ${expected} (${status}): ${ARGN}\n${out}${err}")
    endif()
    set(output "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect pattern)
    if(NOT output MATCHES "${pattern}")
        message(FATAL_ERROR "the output does not match '${pattern}':\n${output}")
    endif()
endfunction()

run(pass ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -DCMAKE_PREFIX_PATH=${PREFIX})
run(fail ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/build --output-on-failure)
expect("rings [.]+ *Passed")
expect("rings-changed [.]+\\*\\*\\*Failed")
expect("rings-centre [.]+ *Passed")
expect("rings-exact [.]+ *Passed")
# The zeros reach gratin: an exact comparison, at frame 0.
file(READ ${WORK}/build/CTestTestfile.cmake tests)
if(NOT tests MATCHES "--frame@@0" OR NOT tests MATCHES "--threshold@@0@@--max-outliers@@0@@--max@@0")
    message(FATAL_ERROR "rings-exact's zeros were dropped:\n${tests}")
endif()
expect("rings-changed: the render differs from its baseline")
expect("render: +${WORK}/build/gratin-image-tests/rings-changed.png")
expect("difference: ${WORK}/build/gratin-image-tests/rings-changed-diff.png")
foreach(file rings-changed.png rings-changed-diff.png)
    if(NOT EXISTS ${WORK}/build/gratin-image-tests/${file})
        message(FATAL_ERROR "the failure names ${file}, which is not there")
    endif()
endforeach()
# Promoting the changed render: that test passes, and the baseline is now the changed picture,
# which the unchanged test no longer matches.
run(pass ${CMAKE_COMMAND} -E env GRATIN_PROMOTE_BASELINES=1
    ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/build -R rings-changed --output-on-failure -V)
expect("promoted .*rings-changed.png to the baseline ${WORK}/src/baselines/rings.png")
run(pass ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/build -R rings-changed)
run(fail ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/build -R "^rings$")
# A missing baseline is its own failure, with the command that promotes one.
file(REMOVE ${WORK}/src/baselines/rings.png)
run(fail ${CMAKE_CTEST_COMMAND} --test-dir ${WORK}/build -R "^rings$" --output-on-failure)
expect("rings: no baseline")
expect("promote it: GRATIN_PROMOTE_BASELINES=1")
