# The headless command-line tool: its commands in a static library (the CLI fuzzer parses with
# them), and main().
add_library(gratin-cli STATIC
    cli/CommandLine.cpp
    cli/RenderOptions.cpp
    cli/RenderCommand.cpp
    cli/InfoCommand.cpp
    cli/CompareCommand.cpp
    cli/NodesCommand.cpp
    cli/ExtractCommand.cpp
    cli/FrameOutput.cpp
    cli/Sweep.cpp
    cli/ContactSheet.cpp
    cli/Distribution.cpp
    cli/Watchdog.cpp
)
target_include_directories(gratin-cli PUBLIC cli)
# FreeType renders the contact sheets' labels (with Debian's DejaVu fonts).
find_package(Freetype REQUIRED)
target_link_libraries(gratin-cli PUBLIC Gratin::Engine Gratin::Nodes PRIVATE Freetype::Freetype)
# Open MPI (Debian's libopenmpi-dev) splits batch renders between the ranks of mpirun.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
    target_link_libraries(gratin-cli PUBLIC MPI::MPI_CXX)
    target_compile_definitions(gratin-cli PRIVATE GRATIN_HAVE_MPI)
else()
    message(WARNING "MPI not found: gratin render will not split work under mpirun (install libopenmpi-dev)")
endif()
add_executable(gratin cli/main.cpp)
target_link_libraries(gratin PRIVATE gratin-cli)
install(TARGETS gratin RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(gratin gratin-filters)

if(NOT GRATIN_BUILD_WORKBENCH)
    return()
endif()
# The Qt6 workbench: its widgets in a static library (the Qt tests drive them), and the
# application. app/document: the open pipeline, its undo commands, files and GPU context;
# app/graph: the node editor and the node library; app/viewer: the viewer and the comparison;
# app/panels: parameters, settings, GLSL, animation, timings and log, dialogs.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
gratin_embed_glsl(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/WorkbenchShaders.h
                  FILES ${CMAKE_CURRENT_SOURCE_DIR}/app/viewer/textureDisplay.glsl)
add_library(gratin-workbench-ui STATIC
    app/Application.cpp
    app/document/Autosave.cpp
    app/document/DataFileNodes.cpp
    app/document/Document.cpp
    app/document/EvaluationWatch.cpp
    app/document/EditCommands.cpp
    app/document/EngineThread.cpp
    app/document/FrameStore.cpp
    app/document/GpuContext.cpp
    app/document/TemplateFiles.cpp
    app/graph/GraphItems.cpp
    app/graph/GraphScene.cpp
    app/graph/GraphView.cpp
    app/graph/NodeLibraryPanel.cpp
    app/graph/NodeTypeSearch.cpp
    app/viewer/ComparisonPanel.cpp
    app/viewer/TextureDrawer.cpp
    app/viewer/ViewControls.cpp
    app/viewer/ViewSettings.cpp
    app/viewer/ViewerMemory.cpp
    app/viewer/ViewerPanel.cpp
    app/viewer/ViewerWidget.cpp
    app/panels/AnimationPanel.cpp
    app/panels/CodeEditor.cpp
    app/panels/CurveEditor.cpp
    app/panels/GenericNodeDialog.cpp
    app/panels/GlslHighlighter.cpp
    app/panels/LogPanel.cpp
    app/panels/NodeExportDialog.cpp
    app/panels/NodeSettingsEditor.cpp
    app/panels/ParameterPanel.cpp
    app/panels/RenderSettingsFields.cpp
    app/panels/SettingsDialog.cpp
    app/panels/ShaderPanel.cpp
    app/panels/TimingsPanel.cpp
    app/panels/TransferFunctionEditor.cpp
    app/MainWindow.cpp
)
set_target_properties(gratin-workbench-ui PROPERTIES AUTOMOC ON)
# libepoxy must come before any GL header, and Qt's headers include GL's: first in every file.
target_precompile_headers(gratin-workbench-ui PUBLIC <epoxy/gl.h>)
target_include_directories(gratin-workbench-ui PUBLIC app PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# Pipelines under the shipped examples open as templates (Save goes to Save As).
target_compile_definitions(gratin-workbench-ui PRIVATE
    GRATIN_BUNDLED_EXAMPLES="${CMAKE_SOURCE_DIR}/Examples")
target_link_libraries(gratin-workbench-ui PUBLIC Gratin::Engine Gratin::Nodes
                      Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)

add_executable(gratin-workbench app/main.cpp)
target_link_libraries(gratin-workbench PRIVATE gratin-workbench-ui)
install(TARGETS gratin-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(gratin-workbench gratin-filters)
