# Image regression: renders a pipeline headless and compares it with a baseline that a person
# looked at. On failure the render and a difference image (x10) stay beside the test for review.
#   GRATIN     the gratin executable
#   PIPELINE   .gratin file
#   BASELINE   reference PNG or EXR
#   OUTPUT     where to write the render (its folder is created)
#   THRESHOLD  largest RMSE of any one channel that passes
#   MAX_OUTLIERS  most pixels that may differ by more than 0.25 in a channel (default 2: a
#              rasterizer may place an edge pixel differently; a block far off never passes)
#              Alternatives NAME_1.png, NAME_2.png ... beside BASELINE are valid pictures too.
#   ARGS       extra render arguments (optional, joined with "%%", so the whole call can itself be nested in a RunAndCheck test)
string(REPLACE "%%" ";" ARGS "${ARGS}")
get_filename_component(out_dir ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --output ${OUTPUT} ${ARGS}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("render: ${status}\n${out}${err}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "render failed with status ${status}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/CompareWithBaselines.cmake)
