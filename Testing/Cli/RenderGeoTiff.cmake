# Renders a node of a terrain pipeline to a GeoTIFF and checks with gdalinfo (GDAL's own tool,
# as a GIS user would) that the georeferencing arrived (ctest drives it with cmake -P).
#   GRATIN, GDALINFO   the programs
#   PIPELINE, NODE     what to render
#   OUTPUT, TIFF       the .tif to write and its samples (float32 or uint8)
#   EXPECT             regexes gdalinfo's output must match, joined with "@@"
execute_process(COMMAND ${GRATIN} render ${PIPELINE} --node ${NODE} --output ${OUTPUT}
                        --tiff ${TIFF}
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gratin render failed (${status}):\n${err}")
endif()
execute_process(COMMAND ${GDALINFO} -stats ${OUTPUT} RESULT_VARIABLE status OUTPUT_VARIABLE info
                ERROR_VARIABLE err)
message("${info}")
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gdalinfo failed (${status}):\n${err}")
endif()
string(REPLACE "@@" ";" EXPECT "${EXPECT}")
foreach(pattern IN LISTS EXPECT)
    if(NOT info MATCHES "${pattern}")
        message(FATAL_ERROR "gdalinfo's report does not match: ${pattern}")
    endif()
endforeach()
