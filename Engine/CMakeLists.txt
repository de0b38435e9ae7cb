# Gratin::Engine — the core library. Links OpenGL and EGL (both through libepoxy), pugixml, OpenEXR and
# libpng; never Qt or VTK (DESIGN.md: the linker proves the boundary). pugixml is private: no public
# header includes it, so the XML library is not part of the node and plugin API.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(pugixml REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)

add_library(GratinEngine SHARED
    src/AtomicFile.cpp
    src/Error.cpp
    src/Text.cpp
    src/Log.cpp
    src/ImageFile.cpp
    src/ImageCompare.cpp
    src/Curve.cpp
    src/Parameter.cpp
    src/Node.cpp
    src/MeshData.cpp
    src/NodeFile.cpp
    src/NodeLibrary.cpp
    src/NodeRegistry.cpp
    src/Graph.cpp
    src/GroupNode.cpp
    src/Grouping.cpp
    src/GraphEdit.cpp
    src/ShaderHeader.cpp
    src/GenericNode.cpp
    src/FullscreenGenericNode.cpp
    src/Camera.cpp
    src/GenericGridNode.cpp
    src/GenericMeshNode.cpp
    src/GenericImageNode.cpp
    src/GenericPingPongNode.cpp
    src/GenericPyramidNode.cpp
    src/GenericSplatNode.cpp
    src/PipelineFile.cpp
    src/RenderSettings.cpp
    src/PluginNode.cpp
    src/PipelineXml.cpp
    src/NodeSettingsXml.cpp
    src/Setting.cpp
    src/XmlValues.cpp
    src/gl/HeadlessContext.cpp
    src/gl/DebugOutput.cpp
    src/gl/Texture.cpp
    src/gl/Framebuffer.cpp
    src/gl/Program.cpp
    src/gl/GpuTransfer.cpp
    src/gl/FullscreenTriangle.cpp
    src/gl/RenderTargets.cpp
    src/gl/Mesh.cpp
    src/gl/NodeTimer.cpp
)
add_library(Gratin::Engine ALIAS GratinEngine)
set_target_properties(GratinEngine PROPERTIES OUTPUT_NAME gratin-engine EXPORT_NAME Engine)
target_include_directories(GratinEngine
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE src)
target_link_libraries(GratinEngine
    PUBLIC PkgConfig::EPOXY glm::glm
    PRIVATE pugixml::pugixml OpenEXR::OpenEXR PNG::PNG ${CMAKE_DL_LIBS})
# KHR_debug messages reach the engine log in debug builds (and whenever GRATIN_GL_DEBUG=1).
target_compile_definitions(GratinEngine PRIVATE $<$<CONFIG:Debug>:GRATIN_GL_DEBUG_DEFAULT=1>)

install(TARGETS GratinEngine EXPORT GratinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
