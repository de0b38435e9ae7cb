# gratin_add_plugin(TARGET source.cpp ...)
# Builds a Gratin plugin: a shared module with the GRATIN_PLUGIN entry point, linked to the
# engine, exporting nothing else. Put the resulting TARGET.so in a directory listed in
# GRATIN_NODE_PATH (or the settings file's node-path) and Gratin loads it.
function(gratin_add_plugin target)
    add_library(${target} MODULE ${ARGN})
    target_link_libraries(${target} PRIVATE Gratin::Engine)
    target_compile_features(${target} PRIVATE cxx_std_20)
    set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                          VISIBILITY_INLINES_HIDDEN ON)
endfunction()
