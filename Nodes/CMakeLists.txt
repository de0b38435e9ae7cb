# Gratin::Nodes — built-in nodes written against the same API a user plugin uses.
add_library(GratinNodes SHARED
    ImageLoaderNode.cpp
    BuiltinNodes.cpp
)
add_library(Gratin::Nodes ALIAS GratinNodes)
set_target_properties(GratinNodes PROPERTIES OUTPUT_NAME gratin-nodes)
target_include_directories(GratinNodes PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(GratinNodes PUBLIC Gratin::Engine)
