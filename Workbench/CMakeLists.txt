# The headless command-line tool.
add_executable(gratin
    cli/main.cpp
    cli/CommandLine.cpp
    cli/RenderCommand.cpp
    cli/InfoCommand.cpp
    cli/CompareCommand.cpp
    cli/NodesCommand.cpp
    cli/FrameOutput.cpp
)
target_link_libraries(gratin PRIVATE Gratin::Engine Gratin::Nodes)
install(TARGETS gratin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(gratin gratin-filters)

# The Qt6 workbench: its widgets in a static library (the Qt tests drive them), and the
# application.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
gratin_embed_glsl(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/WorkbenchShaders.h
                  FILES ${CMAKE_CURRENT_SOURCE_DIR}/app/textureDisplay.glsl)
add_library(gratin-workbench-ui STATIC
    app/GpuContext.cpp
    app/ViewSettings.cpp
    app/TextureDrawer.cpp
    app/Document.cpp
    app/EditCommands.cpp
    app/GraphItems.cpp
    app/GraphScene.cpp
    app/GraphView.cpp
    app/NodeLibraryPanel.cpp
    app/ViewerWidget.cpp
    app/ViewControls.cpp
    app/ViewerPanel.cpp
    app/ComparisonPanel.cpp
    app/ParameterPanel.cpp
    app/NodeSettingsEditor.cpp
    app/RenderSettingsFields.cpp
    app/FileSettings.cpp
    app/CodeEditor.cpp
    app/GlslHighlighter.cpp
    app/ShaderPanel.cpp
    app/CurveEditor.cpp
    app/AnimationPanel.cpp
    app/LogPanel.cpp
    app/TimingsPanel.cpp
    app/GenericNodeDialog.cpp
    app/NodeExportDialog.cpp
    app/SettingsDialog.cpp
    app/Autosave.cpp
    app/MainWindow.cpp
)
set_target_properties(gratin-workbench-ui PROPERTIES AUTOMOC ON)
# libepoxy must come before any GL header, and Qt's headers include GL's: first in every file.
target_precompile_headers(gratin-workbench-ui PUBLIC <epoxy/gl.h>)
target_include_directories(gratin-workbench-ui PUBLIC app PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(gratin-workbench-ui PUBLIC Gratin::Engine Gratin::Nodes
                      Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)

add_executable(gratin-workbench app/main.cpp)
target_link_libraries(gratin-workbench PRIVATE gratin-workbench-ui)
install(TARGETS gratin-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(gratin-workbench gratin-filters)
