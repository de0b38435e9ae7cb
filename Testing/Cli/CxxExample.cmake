# A numbered C++ example of Examples/Cxx, as a user builds it: configured and built out of tree
# against the installed package (PREFIX, made by the package.install test), run, and its image
# compared with a baseline that was looked at.
#   SOURCE_DIR  the repository    PREFIX  the installed Gratin    WORK  scratch folder
#   EXAMPLE     folder under Examples/Cxx, also the program's name
#   ARGS        the program's arguments, joined with "%%"; {output} stands for OUTPUT
#   OUTPUT      the image the program writes   BASELINE  THRESHOLD  as RenderAndCompare.cmake
#   STDOUT      a regular expression the program's output must match (optional)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}${err}")
    endif()
    set(run_output "${out}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE ${WORK})
file(REMOVE ${OUTPUT})  # a picture of an earlier run must not pass for this one
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/Examples/Cxx/${EXAMPLE} -B ${WORK} -G Ninja
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
run(${CMAKE_COMMAND} --build ${WORK})
string(REPLACE "%%" ";" ARGS "${ARGS}")
string(REPLACE "{output}" "${OUTPUT}" ARGS "${ARGS}")
run(${WORK}/${EXAMPLE} ${ARGS})
message("${EXAMPLE}: ${run_output}")
if(DEFINED STDOUT AND NOT run_output MATCHES "${STDOUT}")
    message(FATAL_ERROR "${EXAMPLE}'s output does not match '${STDOUT}'")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/CompareWithBaselines.cmake)
