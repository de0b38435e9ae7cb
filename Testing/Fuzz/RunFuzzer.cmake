# Runs one fuzz target on its corpus and seeds, in two steps:
#   1. every input once (-runs=0): the seeds, the corpus so far. A crash there is a known input
#      that regressed, and fails the test;
#   2. fuzzing for GRATIN_FUZZ_SECONDS (environment; 30 by default, CI's smoke run). What it
#      finds is kept in the findings folder and reported; it fails the test only with
#      GRATIN_FUZZ_STRICT=1 (the long runs), since a commit's CI must not depend on what a few
#      random seconds find in third-party readers (Documentation/reliability.md, "Runs").
# Each run appends to RUNS (a tab-separated log: date, target, seconds fuzzed (fewer than asked
# when a finding stops it), executions, coverage, features, corpus files, status).
#   FUZZER (program), TARGET (its name), CORPUS, SEEDS (folders), RUNS (log file), OPTIONS (list)
string(REPLACE "@@" ";" options "${OPTIONS}")
execute_process(COMMAND ${FUZZER} -runs=0 ${options} ${CORPUS} ${SEEDS}
                RESULT_VARIABLE replayed ERROR_VARIABLE replay_log OUTPUT_QUIET)
if(NOT replayed EQUAL 0)
    message(FATAL_ERROR "${TARGET}: a seed or corpus input fails:\n${replay_log}")
endif()
# The smoke run has a fixed seed, so that a commit's CI runs explore the same inputs; longer
# runs take a new one each time.
set(seconds 30)
list(APPEND options -seed=1)
if(DEFINED ENV{GRATIN_FUZZ_SECONDS})
    set(seconds $ENV{GRATIN_FUZZ_SECONDS})
    list(REMOVE_ITEM options -seed=1)
endif()
string(TIMESTAMP started "%s")
execute_process(COMMAND ${FUZZER} -max_total_time=${seconds} ${options} ${CORPUS} ${SEEDS}
                RESULT_VARIABLE status ERROR_VARIABLE log OUTPUT_VARIABLE out)
string(TIMESTAMP ended "%s")
math(EXPR fuzzed "${ended} - ${started}")
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" ignored "${log}")
set(executions "${CMAKE_MATCH_1}")
string(REGEX MATCHALL "cov: [0-9]+ ft: [0-9]+" progress "${log}")
set(last "")
if(progress)  # none when libFuzzer stops before its first report
    list(GET progress -1 last)
endif()
string(REGEX MATCH "cov: ([0-9]+) ft: ([0-9]+)" ignored "${last}")
file(GLOB corpus_files ${CORPUS}/*)
list(LENGTH corpus_files corpus_size)
string(TIMESTAMP now "%Y-%m-%d %H:%M")
file(APPEND ${RUNS} "${now}\t${TARGET}\t${fuzzed}\t${executions}\t${CMAKE_MATCH_1}\t${CMAKE_MATCH_2}\t${corpus_size}\t${status}\n")
if(NOT status EQUAL 0)
    string(LENGTH "${log}" length)
    math(EXPR start "${length} - 6000")
    if(start LESS 0)
        set(start 0)
    endif()
    string(SUBSTRING "${log}" ${start} -1 tail)
    if("$ENV{GRATIN_FUZZ_STRICT}" STREQUAL "1")
        message(FATAL_ERROR "${TARGET}: libFuzzer stopped with ${status}:\n${tail}")
    endif()
    message(WARNING "${TARGET}: fuzzing found a new input (kept in the findings folder; fix it "
                    "and keep it in Testing/Data/Bad/Fuzz/${TARGET}/):\n${tail}")
endif()
message(STATUS "${TARGET}: ${executions} executions in ${fuzzed} s, cov ${CMAKE_MATCH_1}, ${corpus_size} corpus files")
