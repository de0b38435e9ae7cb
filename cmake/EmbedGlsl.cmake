# gratin_embed_glsl(OUTPUT header.h FILES a.glsl b.glsl ...)
# Writes a header with one `inline constexpr const char* k<Name>Glsl` per file (a.glsl -> kAGlsl),
# so built-in GLSL lives in .glsl files and is still compiled into the library. Editing a .glsl
# file re-runs the configure step.
function(gratin_embed_glsl)
    cmake_parse_arguments(E "" "OUTPUT" "FILES" ${ARGN})
    set(text "#pragma once\n// Generated from .glsl files by cmake/EmbedGlsl.cmake; edit those instead.\n\n")
    foreach(file ${E_FILES})
        get_filename_component(stem ${file} NAME_WE)
        string(SUBSTRING ${stem} 0 1 first)
        string(TOUPPER ${first} first)
        string(SUBSTRING ${stem} 1 -1 rest)
        file(READ ${file} source)
        string(APPEND text "inline constexpr const char* k${first}${rest}Glsl = R\"glsl(${source})glsl\";\n\n")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    endforeach()
    file(CONFIGURE OUTPUT ${E_OUTPUT} CONTENT "${text}" @ONLY)
endfunction()
