# Fuzz targets, one per input a stranger can hand Gratin (Documentation/reliability.md).
# With GRATIN_FUZZ (the "fuzz" preset: clang, ASan, UBSan) they are libFuzzer programs, each with
# a 30-second smoke test on its corpus. In every other build they are replay programs
# (ReplayMain.cpp) run on their seeds and on the inputs of what fuzzing found
# (Testing/Data/Bad/Fuzz/<target>/), so a fixed finding stays fixed.

add_library(gratin-fuzz-support STATIC FuzzSupport.cpp)
target_link_libraries(gratin-fuzz-support PUBLIC Gratin::Engine Gratin::Nodes)
if(NOT GRATIN_FUZZ)
    add_library(gratin-fuzz-replay STATIC ReplayMain.cpp)
endif()

# Every fuzz target, without the rest of the build: cmake --build build-fuzz --target gratin-fuzzers
add_custom_target(gratin-fuzzers)

set(seed_root ${CMAKE_BINARY_DIR}/fuzz/seeds)
set(corpus_root ${CMAKE_BINARY_DIR}/fuzz/corpus)
set(findings_root ${CMAKE_SOURCE_DIR}/Testing/Data/Bad/Fuzz)
set(data ${CMAKE_SOURCE_DIR}/Testing/Data)

# gratin_fuzz_target(NAME SOURCE LIBRARIES libs... SEEDS globs... [DICT])
function(gratin_fuzz_target name source)
    cmake_parse_arguments(PARSE_ARGV 2 arg "DICT" "" "LIBRARIES;SEEDS")
    set(target gratin-fuzz-${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE gratin-fuzz-support ${arg_LIBRARIES})
    add_dependencies(${target} gratin-filters)
    add_dependencies(gratin-fuzzers ${target})
    if(GRATIN_FUZZ)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    else()
        target_link_libraries(${target} PRIVATE gratin-fuzz-replay)
    endif()

    # The seeds: small files of the repository (large ones would slow every execution).
    set(seeds ${seed_root}/${name})
    file(REMOVE_RECURSE ${seeds})
    file(GLOB seed_files LIST_DIRECTORIES false ${arg_SEEDS}
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*)
    foreach(file ${seed_files})
        file(SIZE ${file} bytes)
        if(bytes LESS_EQUAL 200000)
            file(COPY ${file} DESTINATION ${seeds})
        endif()
    endforeach()

    if(GRATIN_FUZZ)
        set(options -rss_limit_mb=2048 -timeout=20 -print_final_stats=1
                    -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz/findings/${name}-)
        if(arg_DICT)
            list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/gratin.dict)
        endif()
        file(MAKE_DIRECTORY ${corpus_root}/${name} ${CMAKE_BINARY_DIR}/fuzz/findings)
        # GRATIN_FUZZ_SECONDS=3600 ctest --test-dir build-fuzz for the long runs.
        list(JOIN options "@@" joined)
        add_test(NAME fuzz.${name}
                 COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DTARGET=${name}
                         -DCORPUS=${corpus_root}/${name} -DSEEDS=${seeds}
                         -DRUNS=${CMAKE_BINARY_DIR}/fuzz/runs.tsv "-DOPTIONS=${joined}"
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake)
        set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 100000 LABELS fuzz ENVIRONMENT
            "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/Testing/Sanitizers/lsan.supp:print_suppressions=0")
    else()
        set(inputs ${seeds})
        if(IS_DIRECTORY ${findings_root}/${name})
            list(APPEND inputs ${findings_root}/${name})
        endif()
        add_test(NAME fuzz.${name}.replay COMMAND ${target} ${inputs})
        set_tests_properties(fuzz.${name}.replay PROPERTIES TIMEOUT 300 LABELS fuzz-replay)
    endif()
endfunction()

gratin_fuzz_target(pipeline PipelineFuzzer.cpp DICT
    SEEDS ${CMAKE_SOURCE_DIR}/Examples/pipelines/*.gratin ${CMAKE_SOURCE_DIR}/Examples/*/*.gratin
          ${data}/*.gratin ${data}/Bad/*.gratin)
gratin_fuzz_target(node-file NodeFileFuzzer.cpp DICT
    SEEDS ${CMAKE_SOURCE_DIR}/Nodes/library/*.gratin-node ${CMAKE_SOURCE_DIR}/Examples/*/*.gratin-node)
gratin_fuzz_target(parameter-text ParameterTextFuzzer.cpp DICT)
gratin_fuzz_target(command-line CommandLineFuzzer.cpp LIBRARIES gratin-cli)
gratin_fuzz_target(mesh-reader MeshReaderFuzzer.cpp LIBRARIES Gratin::Readers
    SEEDS ${data}/*.obj ${data}/*.ply ${data}/*.vtk ${data}/*.vtp ${data}/Bad/*.ply)
gratin_fuzz_target(image-reader ImageReaderFuzzer.cpp LIBRARIES Gratin::Readers
    SEEDS ${data}/*.png ${data}/*.exr ${data}/*.jpg ${data}/*.tif ${data}/Bad/*.jpg)
gratin_fuzz_target(volume-reader VolumeReaderFuzzer.cpp LIBRARIES Gratin::Readers
    SEEDS ${data}/*.vti ${data}/*.slc)
gratin_fuzz_target(terrain-reader TerrainReaderFuzzer.cpp LIBRARIES Gratin::Readers
    SEEDS ${data}/SainteHelens.tif ${data}/elev_vinschgau.tif)
