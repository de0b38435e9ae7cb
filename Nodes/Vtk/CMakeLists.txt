# Gratin::Vtk — the VTK bridge: Image <-> vtkImageData, vtkPolyData -> mesh,
# vtkGratinImageFilter (a Gratin pipeline as a VTK image filter) and the VTK scene node (a
# renderer's props as a texture). VTK is part of its API, so it links VTK publicly;
# find_package(Gratin COMPONENTS Vtk) gives it (see GratinConfig).
set(GRATIN_VTK_BRIDGE_MODULES CommonCore CommonDataModel CommonExecutionModel RenderingCore
                              RenderingOpenGL2)
list(TRANSFORM GRATIN_VTK_BRIDGE_MODULES PREPEND VTK:: OUTPUT_VARIABLE bridge_vtk_targets)
add_library(GratinVtk SHARED
    ImageConversion.cpp
    MeshConversion.cpp
    VtkCameraLink.cpp
    VtkSceneNode.cpp
    vtkGratinImageFilter.cpp
)
add_library(Gratin::Vtk ALIAS GratinVtk)
set_target_properties(GratinVtk PROPERTIES OUTPUT_NAME gratin-vtk EXPORT_NAME Vtk)
target_include_directories(GratinVtk PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(GratinVtk PUBLIC Gratin::Nodes ${bridge_vtk_targets})
vtk_module_autoinit(TARGETS GratinVtk MODULES ${bridge_vtk_targets})

install(TARGETS GratinVtk EXPORT GratinVtkTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
