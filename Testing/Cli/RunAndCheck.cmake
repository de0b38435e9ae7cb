# Runs one command and checks its exit status and output (ctest drives it with cmake -P).
#   CMD            the command, its arguments joined with "@@"
#   EXPECT_EXIT    expected exit status
#   EXPECT_STDOUT  regex the standard output must match (optional)
#   EXPECT_STDERR  regex the standard error must match (optional)
#   WORKING_DIR    where to run (optional)
# Lists travel through ctest joined with "@@" (a ";" would be split on the way).
string(REPLACE "@@" ";" CMD "${CMD}")
if(NOT WORKING_DIR)
    set(WORKING_DIR ${CMAKE_CURRENT_BINARY_DIR})
endif()
execute_process(COMMAND ${CMD} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                WORKING_DIRECTORY ${WORKING_DIR})
message("exit status: ${status}\n--- stdout:\n${out}--- stderr:\n${err}")
if(NOT status STREQUAL EXPECT_EXIT)
    message(FATAL_ERROR "expected exit status ${EXPECT_EXIT}, got ${status}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
    message(FATAL_ERROR "standard output does not match: ${EXPECT_STDOUT}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
    message(FATAL_ERROR "standard error does not match: ${EXPECT_STDERR}")
endif()
