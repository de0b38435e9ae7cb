# Renders 12 frames to a video through ffmpeg and checks, with ffprobe, that it holds 12 frames
# of the node's size (padded to even).  GRATIN, FFPROBE, PIPELINE, OUTPUT
file(REMOVE ${OUTPUT})
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --frames 0-11 --size 64x96 --output ${OUTPUT}
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_VARIABLE out)
message("${out}${err}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "video render failed with status ${status}")
endif()
execute_process(COMMAND ${FFPROBE} -v error -count_frames -select_streams v:0
                        -show_entries stream=nb_read_frames,width,height -of csv=p=0 ${OUTPUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE probe)
string(STRIP "${probe}" probe)
message("ffprobe: ${probe}")
if(NOT probe STREQUAL "64,96,12")
    message(FATAL_ERROR "expected 64x96 with 12 frames, ffprobe says '${probe}'")
endif()
