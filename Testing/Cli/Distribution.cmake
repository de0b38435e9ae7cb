# Distributed batch renders equal the single-process one, file for file and bit for bit: two
# mpirun ranks, and two shards of a job array; the sheet too.
#   GRATIN, PIPELINE (animated), MPIEXEC (empty: no MPI test), DIR
file(REMOVE_RECURSE ${DIR})
set(job render ${PIPELINE} --size 64x96 --frames 0-3 --vary flame.intensity=0.5,1)

function(run folder)
    file(MAKE_DIRECTORY ${DIR}/${folder})
    # One llvmpipe thread per process, so that the processes do not fight over the cores.
    execute_process(COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=1 ${ARGN}
                    WORKING_DIRECTORY ${DIR}/${folder}
                    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${ARGN}: exit ${status}\n${out}${err}")
    endif()
    set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

function(same_as_single folder)
    file(GLOB expected RELATIVE ${DIR}/single ${DIR}/single/*.png)
    file(GLOB got RELATIVE ${DIR}/${folder} ${DIR}/${folder}/*.png)
    list(LENGTH expected count)
    if(NOT count EQUAL 12 OR NOT "${expected}" STREQUAL "${got}")
        message(FATAL_ERROR "${folder}: files ${got}, expected the 8 images and 4 sheets: ${expected}")
    endif()
    foreach(file ${expected})
        execute_process(COMMAND ${GRATIN} compare ${DIR}/single/${file} ${DIR}/${folder}/${file}
                                --threshold 0 --max-outliers 0
                        RESULT_VARIABLE status OUTPUT_VARIABLE out)
        if(NOT status EQUAL 0)
            message(FATAL_ERROR "${folder}/${file} differs from the single-process render:\n${out}")
        endif()
    endforeach()
    message("${folder}: the same ${count} files, bit for bit")
endfunction()

run(single ${GRATIN} ${job} --output "f-####.png" --sheet "sheet-####.png")
# Two shards, then the sheets from their images (--resume renders nothing).
run(shards ${GRATIN} ${job} --output "f-####.png" --shard 0/2)
run(shards ${GRATIN} ${job} --output "f-####.png" --shard 1/2)
file(GLOB shard_images ${DIR}/shards/*.png)
list(LENGTH shard_images count)
if(NOT count EQUAL 8)
    message(FATAL_ERROR "the two shards wrote ${count} images, not 8")
endif()
run(shards ${GRATIN} ${job} --output "f-####.png" --sheet "sheet-####.png" --resume)
if(NOT last_output MATCHES ", 0 node runs\\)")
    message(FATAL_ERROR "--resume rendered again what the shards had written:\n${last_output}")
endif()
same_as_single(shards)
# A job array's environment, as Slurm sets it, gives the shard.
run(slurm ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=2
    ${GRATIN} ${job} --output "f-####.png")
if(NOT last_output MATCHES "4 image\\(s\\) here, shard 1 of 2")
    message(FATAL_ERROR "Slurm's array variables were not taken as shard 1 of 2:\n${last_output}")
endif()
if(NOT MPIEXEC)
    message("no MPI in this build: only the shards are tested")
else()
    run(mpi ${MPIEXEC} --oversubscribe --allow-run-as-root -n 2 ${GRATIN} ${job}
        --output "f-####.png" --sheet "sheet-####.png")
    if(NOT last_output MATCHES "\\(8/8, [0-9]+ s left\\)" OR NOT last_output MATCHES "rank 0 of 2")
        message(FATAL_ERROR "rank 0 did not report every rank's progress:\n${last_output}")
    endif()
    same_as_single(mpi)
endif()
