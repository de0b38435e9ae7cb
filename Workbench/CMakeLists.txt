# The headless command-line tool. (The Qt6 workbench application will live beside it.)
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
