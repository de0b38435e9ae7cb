# Renders a node with several outputs to EXR and lists the file's layers.
#   GRATIN, LAYERS (the exr-layers helper), PIPELINE, NODE, OUTPUT, EXPECTED (a regex)
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --node ${NODE} --output ${OUTPUT}
                RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "render failed (${status}): ${err}")
endif()
execute_process(COMMAND ${LAYERS} ${OUTPUT} RESULT_VARIABLE status OUTPUT_VARIABLE layers)
message("layers:\n${layers}")
if(NOT status EQUAL 0 OR NOT layers MATCHES "${EXPECTED}")
    message(FATAL_ERROR "expected layers matching '${EXPECTED}'")
endif()
