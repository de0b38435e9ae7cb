# Gratin::Readers — files to engine data through VTK's readers (no GL here). Images today;
# meshes, volumes and terrain come with the generic object, grid and volume nodes.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)

add_library(GratinReaders SHARED
    src/ImageReader.cpp
    src/VtkMessages.cpp
)
add_library(Gratin::Readers ALIAS GratinReaders)
set_target_properties(GratinReaders PROPERTIES OUTPUT_NAME gratin-readers EXPORT_NAME Readers)
target_include_directories(GratinReaders
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE src)
target_link_libraries(GratinReaders PUBLIC Gratin::Engine PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
vtk_module_autoinit(TARGETS GratinReaders MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOImage)

install(TARGETS GratinReaders EXPORT GratinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
