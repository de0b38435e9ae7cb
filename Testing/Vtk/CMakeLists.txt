# The VTK bridge (Gratin::Vtk): conversions and vtkGratinImageFilter, also inside a VTK render
# window (needs X: Xvfb under ./setup.sh test).
add_executable(gratin-vtk-tests VtkBridgeTest.cpp)
list(TRANSFORM GRATIN_VTK_RENDERING_MODULES PREPEND VTK:: OUTPUT_VARIABLE vtk_rendering)
target_link_libraries(gratin-vtk-tests PRIVATE Gratin::Vtk VTK::IOImage VTK::FiltersSources
                      ${vtk_rendering} GTest::gtest_main)
vtk_module_autoinit(TARGETS gratin-vtk-tests MODULES VTK::IOImage VTK::FiltersSources ${vtk_rendering})
target_compile_definitions(gratin-vtk-tests PRIVATE
    GRATIN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")
gtest_discover_tests(gratin-vtk-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gl;vtk" TIMEOUT 120)
