# Gratin::Engine — the core library. Links OpenGL and EGL (both through libepoxy), pugixml, OpenEXR and
# libpng; never Qt or VTK (DESIGN.md: the linker proves the boundary). pugixml is private: no public
# header includes it, so the XML library is not part of the node and plugin API.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(pugixml REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)

# The sub-modules, each depending only on those before it (Testing/EngineModules.cmake checks
# the includes): core (graph, nodes, parameters, settings, curves, errors; no GL), gl (RAII GL
# objects, the headless context), generic (the generic kinds), io (pipeline, node and image
# files), edit (invertible graph edits), library (registry of built-in types, node library,
# plugins). core is compiled on its own, without GL: gratin-core-check links it alone.
add_library(GratinEngineCore OBJECT
    src/core/Assignment.cpp
    src/core/Camera.cpp
    src/core/Curve.cpp
    src/core/Error.cpp
    src/core/Graph.cpp
    src/core/GroupNode.cpp
    src/core/Grouping.cpp
    src/core/ImageCompare.cpp
    src/core/Log.cpp
    src/core/MeshData.cpp
    src/core/VolumeData.cpp
    src/core/Node.cpp
    src/core/NodeRegistry.cpp
    src/core/Parameter.cpp
    src/core/RasterMetadata.cpp
    src/core/Setting.cpp
    src/core/Text.cpp
)
set_target_properties(GratinEngineCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(GratinEngineCore PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(GratinEngineCore PUBLIC glm::glm)
# C++20 is part of the API (operator<=>, designated initializers): consumers get it too.
target_compile_features(GratinEngineCore PUBLIC cxx_std_20)

add_library(GratinEngine SHARED
    $<TARGET_OBJECTS:GratinEngineCore>
    src/gl/ContextSetAside.cpp
    src/gl/DebugOutput.cpp
    src/gl/Framebuffer.cpp
    src/gl/GlObject.cpp
    src/gl/FullscreenTriangle.cpp
    src/gl/GpuTransfer.cpp
    src/gl/HeadlessContext.cpp
    src/gl/LoadedGlx.cpp
    src/gl/Mesh.cpp
    src/gl/NodeTimer.cpp
    src/gl/Program.cpp
    src/gl/RenderTargets.cpp
    src/gl/Texture.cpp
    src/gl/TextureMemory.cpp
    src/generic/FullscreenGenericNode.cpp
    src/generic/GenericGridNode.cpp
    src/generic/GenericImageNode.cpp
    src/generic/GenericMeshNode.cpp
    src/generic/GenericVolumeNode.cpp
    src/generic/GenericNode.cpp
    src/generic/GenericPingPongNode.cpp
    src/generic/GenericPyramidNode.cpp
    src/generic/GenericSplatNode.cpp
    src/generic/RenderSettings.cpp
    src/generic/ShaderHeader.cpp
    src/io/AtomicFile.cpp
    src/io/ExrFile.cpp
    src/io/FileSettings.cpp
    src/io/ImageFile.cpp
    src/io/LineIndex.cpp
    src/io/NodeFile.cpp
    src/io/NodeSettingsXml.cpp
    src/io/PipelineFile.cpp
    src/io/PipelineXml.cpp
    src/io/PngFile.cpp
    src/io/WriteAccess.cpp
    src/edit/GraphEdit.cpp
    src/library/EngineNodes.cpp
    src/library/NodeLibrary.cpp
    src/library/PluginNode.cpp
)
add_library(Gratin::Engine ALIAS GratinEngine)
set_target_properties(GratinEngine PROPERTIES OUTPUT_NAME gratin-engine EXPORT_NAME Engine)
target_include_directories(GratinEngine
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE src)
target_compile_features(GratinEngine PUBLIC cxx_std_20)
target_link_libraries(GratinEngine
    PUBLIC PkgConfig::EPOXY glm::glm
    PRIVATE pugixml::pugixml OpenEXR::OpenEXR PNG::PNG ${CMAKE_DL_LIBS})
# KHR_debug messages reach the engine log in debug builds (and whenever GRATIN_GL_DEBUG=1).
target_compile_definitions(GratinEngine PRIVATE $<$<CONFIG:Debug>:GRATIN_GL_DEBUG_DEFAULT=1>)

install(TARGETS GratinEngine EXPORT GratinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
