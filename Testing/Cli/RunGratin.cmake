# run(CMD args... [EXIT code] [STDERR regex]): runs ${GRATIN} with args in ${DIR} and fails the
# test unless it exits with EXIT (default 0) and its standard error matches STDERR. Included by
# the CLI test scripts that run several commands.
function(run)
    cmake_parse_arguments(R "" "EXIT;STDERR" "CMD" ${ARGN})
    if(NOT DEFINED R_EXIT)
        set(R_EXIT 0)
    endif()
    execute_process(COMMAND ${GRATIN} ${R_CMD} WORKING_DIRECTORY ${DIR}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL R_EXIT)
        message(FATAL_ERROR "gratin ${R_CMD}: exit ${status}, expected ${R_EXIT}\n${out}${err}")
    endif()
    if(DEFINED R_STDERR AND NOT err MATCHES "${R_STDERR}")
        message(FATAL_ERROR "gratin ${R_CMD}: stderr does not match '${R_STDERR}':\n${err}")
    endif()
endfunction()
