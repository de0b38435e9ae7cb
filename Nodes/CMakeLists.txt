# Built-in nodes, written against the same Node API a user plugin uses.

# Gratin::Nodes: the image, mesh and terrain file nodes, linked into the tools, and the Pipeline
# that scripts use (it owns the context, the node types and the graph).
add_library(GratinNodes SHARED
    ImageInputNode.cpp
    ImageLoaderNode.cpp
    ImageSaverNode.cpp
    GenericObjectNode.cpp
    OutputFile.cpp
    TerrainLoaderNode.cpp
    TransferFunction.cpp
    TransferFunctionNode.cpp
    VolumeNode.cpp
    VolumeProbe.cpp
    BuiltinNodes.cpp
    Pipeline.cpp
    Provenance.cpp
)
add_library(Gratin::Nodes ALIAS GratinNodes)
set_target_properties(GratinNodes PROPERTIES OUTPUT_NAME gratin-nodes EXPORT_NAME Nodes)
target_include_directories(GratinNodes PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# Readers is public: the saver's settings name its GeoTIFF sample types.
target_link_libraries(GratinNodes PUBLIC Gratin::Engine Gratin::Readers PRIVATE OpenSSL::Crypto)
target_compile_definitions(GratinNodes PRIVATE GRATIN_VERSION="${PROJECT_VERSION}")
include(${PROJECT_SOURCE_DIR}/cmake/EmbedGlsl.cmake)
gratin_embed_glsl(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/NodeShaders.h
                  FILES ${CMAKE_CURRENT_SOURCE_DIR}/transferFunction.glsl)
target_include_directories(GratinNodes PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(Vtk)
if(GRATIN_BUILD_PYTHON)
    add_subdirectory(Python)
endif()

# The node library directory: plugins and node files found at run time (NodeLibrary), in the
# build tree as in the installed tree, beside bin/.
set(GRATIN_NODE_DIR ${CMAKE_BINARY_DIR}/lib/gratin/nodes)

gratin_embed_glsl(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/FilterShaders.h
                  FILES ${CMAKE_CURRENT_SOURCE_DIR}/Filters/gaussianBlur.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/fftPass.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonInit.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonCoefficients.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonCoarsen.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonStencil.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonRestrict.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/poissonProlong.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/labSpace.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/colorStatistics.glsl
                        ${CMAKE_CURRENT_SOURCE_DIR}/Filters/colorTransfer.glsl)
add_library(gratin-filters MODULE
    Filters/FiltersPlugin.cpp
    Filters/GaussianBlurNode.cpp
    Filters/FftNode.cpp
    Filters/PoissonNode.cpp
    Filters/ColorTransferNode.cpp
)
target_include_directories(gratin-filters PRIVATE ${CMAKE_CURRENT_BINARY_DIR} Filters)
target_link_libraries(gratin-filters PRIVATE Gratin::Engine)
set_target_properties(gratin-filters PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${GRATIN_NODE_DIR}
                      CXX_VISIBILITY_PRESET hidden)

# Node files (groups shipped as node types), copied beside the plugins.
file(GLOB node_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/library/*.gratin-node)
foreach(file ${node_files})
    # A full destination name: "DIR/" would be taken as a file name while DIR does not exist.
    get_filename_component(name ${file} NAME)
    configure_file(${file} ${GRATIN_NODE_DIR}/${name} COPYONLY)
endforeach()

install(TARGETS GratinNodes EXPORT GratinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS gratin-filters LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gratin/nodes)
install(FILES ${node_files} DESTINATION ${CMAKE_INSTALL_LIBDIR}/gratin/nodes)
