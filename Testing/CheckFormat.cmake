# Fails when a C++ file of the project is not as clang-format (.clang-format) writes it
# (ctest runs it with cmake -P). Fix with: clang-format -i FILE, or for the whole tree
#   git ls-files '*.cpp' '*.h' | xargs clang-format -i
#   SOURCE_DIR     the repository
#   CLANG_FORMAT   the clang-format program
set(files "")
foreach(folder Engine Nodes Readers Workbench Testing Examples)
    file(GLOB_RECURSE found ${SOURCE_DIR}/${folder}/*.cpp ${SOURCE_DIR}/${folder}/*.h)
    list(APPEND files ${found})
endforeach()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${files}
                RESULT_VARIABLE status ERROR_VARIABLE report)
list(LENGTH files count)
if(NOT status EQUAL 0)
    string(REGEX MATCHALL "[^\n]*: error: [^\n]*" lines "${report}")
    list(LENGTH lines problems)
    string(REPLACE ";" "\n" lines "${lines}")
    message(FATAL_ERROR "${problems} places are not clang-formatted:\n${lines}")
endif()
message(STATUS "${count} files clang-formatted")
