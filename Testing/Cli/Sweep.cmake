# Parameter sweeps: the Cartesian product of --vary values, each image under a name carrying its
# values and equal to a single render with the same --set; a labelled sheet; --resume; a
# failing variant does not stop the others.
#   GRATIN, PIPELINE (pattern.gratin: node rings, parameters frequency and center), DIR
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})

include(${CMAKE_CURRENT_LIST_DIR}/RunGratin.cmake)

# 3 x 2 variants, a range and a list (a vector value with spaces), and their sheet.
run(CMD render ${PIPELINE} --size 96x64 --output sweep.png --vary rings.frequency=4:12:3
        "--vary" "rings.center=0.5 0.5,0.2 0.8" --sheet sheet.png)
set(names "")
foreach(f 4 8 12)
    foreach(c 0.5_0.5 0.2_0.8)
        set(file ${DIR}/sweep-frequency-${f}-center-${c}.png)
        if(NOT EXISTS ${file})
            message(FATAL_ERROR "no ${file}")
        endif()
    endforeach()
endforeach()
# A variant is the single render with the same --set, bit for bit.
run(CMD render ${PIPELINE} --size 96x64 --output single.png --set rings.frequency=8
        "--set" "rings.center=0.2 0.8")
run(CMD compare sweep-frequency-8-center-0.2_0.8.png single.png --threshold 0 --max-outliers 0)
run(CMD compare sweep-frequency-4-center-0.2_0.8.png single.png --threshold 0 EXIT 1)
# The sheet: 3 columns (frequency) by 2 rows (center) of 96x64 cells, with labels above each.
execute_process(COMMAND ${GRATIN} compare sheet.png sweep-frequency-4-center-0.5_0.5.png
                WORKING_DIRECTORY ${DIR} ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT "${out}${err}" MATCHES "sizes differ: 320x228 vs 96x64")
    message(FATAL_ERROR "the sheet is not 3 x 2 cells of 96x64 with labels: ${out}${err}")
endif()
# An image made otherwise (another size) is not taken for one of the sweep's by --resume.
run(CMD render ${PIPELINE} --size 32x32 --output sweep-frequency-12-center-0.2_0.8.png
        --set rings.frequency=12 "--set" "rings.center=0.2 0.8")
run(CMD render ${PIPELINE} --size 96x64 --output sweep.png --vary rings.frequency=4:12:3
        "--vary" "rings.center=0.5 0.5,0.2 0.8" --resume
    STDERR "sweep-frequency-12-center-0.2_0.8.png was made otherwise: rendered again")
run(CMD compare sweep-frequency-12-center-0.2_0.8.png sweep-frequency-12-center-0.5_0.5.png EXIT 1
    STDERR "")
# --resume renders nothing that is already there.
file(REMOVE ${DIR}/sweep-frequency-12-center-0.5_0.5.png)
run(CMD render ${PIPELINE} --size 96x64 --output sweep.png --vary rings.frequency=4:12:3
        "--vary" "rings.center=0.5 0.5,0.2 0.8" --resume
    STDERR "frequency=4  center=0.5 0.5 \\(already there\\).*frequency=12  center=0.5 0.5 \\(3/6")
# A failing variant (a value of the wrong type) is listed; the others are written.
file(REMOVE ${DIR}/sweep-frequency-4-center-0.5_0.5.png)
run(CMD render ${PIPELINE} --size 96x64 --output bad.png --vary rings.frequency=4,high,12
    EXIT 2 STDERR "1 of 3 image\\(s\\) failed:.*frequency=high: .*expects 1 number")
foreach(f 4 12)
    if(NOT EXISTS ${DIR}/bad-frequency-${f}.png)
        message(FATAL_ERROR "variant ${f} was not written after another one failed")
    endif()
endforeach()
# Two values that read the same in a file name, a target given twice: refused before rendering.
run(CMD render ${PIPELINE} --output clash.png "--vary" "rings.center=0.5 0.5,0.5_0.5" EXIT 2
    STDERR "would both be written to clash-center-0.5_0.5.png")
run(CMD render ${PIPELINE} --vary rings.frequency=2,4 --vary rings.frequency=8 EXIT 2
    STDERR "--vary rings.frequency is given twice")
# Errors that name the option.
run(CMD render ${PIPELINE} --vary rings.frequency EXIT 2 STDERR "--vary expects NODE.PARAM=A,B,C")
run(CMD render ${PIPELINE} --vary rings.frequency=0:1:0 EXIT 2 STDERR "COUNT is a whole number")
run(CMD render ${PIPELINE} --sheet s.png EXIT 2 STDERR "--sheet lays out the images of --vary")
# The sheet says how to make it again.
run(CMD render sheet.png EXIT 2 STDERR "is a contact sheet: run its sweep again")
