# Tests that need an OpenGL 4.5 context (EGL: llvmpipe headless, or a GPU).
add_executable(gratin-gl-tests
    GlTestContext.cpp
    GenericImageNodeGLTest.cpp
    GpuTransferGLTest.cpp
    GlObjectsGLTest.cpp
    GroupGLTest.cpp
    BuiltinNodesGLTest.cpp
    PluginNodeGLTest.cpp
    GenericKindsGLTest.cpp
    NodeTimerGLTest.cpp
    MeshStagesGLTest.cpp
    ColorTransferPyramidGLTest.cpp
    HeadlessContextGLTest.cpp
    UndoCountersGLTest.cpp
    TerrainGLTest.cpp
    LeakSoakGLTest.cpp
    EvaluationModesGLTest.cpp
)
target_link_libraries(gratin-gl-tests PRIVATE gratin-test-support Gratin::Readers GDAL::GDAL
                      GTest::gtest_main)
target_compile_definitions(gratin-gl-tests PRIVATE
    GRATIN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data"
    GRATIN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/Examples")
# Under ctest a missing context is a failure, not a skip: CI must prove the GPU path.
gtest_discover_tests(gratin-gl-tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GRATIN_REQUIRE_GL=1" LABELS gl)

# The scripting API (gratin::Pipeline): each Pipeline makes its own context, so these tests run
# apart from the shared context of gratin-gl-tests.
add_executable(gratin-pipeline-tests PipelineGLTest.cpp)
target_link_libraries(gratin-pipeline-tests PRIVATE Gratin::Nodes GTest::gtest_main)
add_dependencies(gratin-pipeline-tests gratin-filters)
target_compile_definitions(gratin-pipeline-tests PRIVATE
    GRATIN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/Examples")
gtest_discover_tests(gratin-pipeline-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gl;scripting")

# Scientists' data through the same Pipeline API: the volume kind and the transfer function,
# a mesh's own per-vertex arrays.
add_executable(gratin-data-tests VolumeGLTest.cpp MeshAttributesGLTest.cpp)
target_link_libraries(gratin-data-tests PRIVATE gratin-test-support Gratin::Nodes GTest::gtest_main)
gtest_discover_tests(gratin-data-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gl;data")
