# Plugins for the plugin-loading tests, each in its own folder so tests can load them one by one.
foreach(plugin GoodPlugin WrongAbiPlugin ThrowingPlugin NotAPlugin FilePlugin)
    add_library(${plugin} MODULE ${plugin}.cpp)
    target_link_libraries(${plugin} PRIVATE Gratin::Engine)
    set_target_properties(${plugin} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${plugin})
endforeach()
