# A Python example of Examples/Python run against the installed package (PREFIX, made by the
# package.install test; PYTHONPATH is its dist-packages folder), its image compared with a
# baseline that was looked at.
#   PYTHON  SITE (the installed module's folder)  SCRIPT  ARGS ("%%"-joined; {output} is OUTPUT)
#   OUTPUT  BASELINE  THRESHOLD  GRATIN   as RenderAndCompare.cmake;  STDOUT (optional regex)
string(REPLACE "%%" ";" ARGS "${ARGS}")
string(REPLACE "{output}" "${OUTPUT}" ARGS "${ARGS}")
get_filename_component(out_dir ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
file(REMOVE ${OUTPUT})  # a picture of an earlier run must not pass for this one
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SITE} ${PYTHON} ${SCRIPT} ${ARGS}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${SCRIPT}: ${status}\n${out}${err}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "${SCRIPT} failed with status ${status}")
endif()
if(DEFINED STDOUT AND NOT out MATCHES "${STDOUT}")
    message(FATAL_ERROR "${SCRIPT}'s output does not match '${STDOUT}'")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/CompareWithBaselines.cmake)
