# Runs a benchmark program once as a smoke test (ctest drives it with cmake -P) and fails unless
# it exits 0, ran at least one benchmark, and no benchmark reported an error. Google Benchmark
# exits 0 after SkipWithError ("ERROR OCCURRED") and after a filter that matches nothing, so the
# exit status alone proves nothing.
#   CMD   the command, its arguments joined with "@@"
string(REPLACE "@@" ";" CMD "${CMD}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "the benchmark exited with ${status}")
endif()
if("${out}${err}" MATCHES "ERROR OCCURRED[^\n]*")
    message(FATAL_ERROR "a benchmark reported an error: ${CMAKE_MATCH_0}")
endif()
if(NOT out MATCHES "\nBM_[^\n]+")
    message(FATAL_ERROR "no benchmark ran (a filter that matches nothing?)")
endif()
