find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by tests and benchmarks: CPU-only counting nodes, a registry of built-ins.
add_library(gratin-test-support STATIC Support/TestNodes.cpp Support/BuiltinRegistry.cpp
            Support/RawImageFiles.cpp Support/TestRasters.cpp)
target_include_directories(gratin-test-support PUBLIC Support)
target_compile_definitions(gratin-test-support PUBLIC
    GRATIN_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
target_link_libraries(gratin-test-support PUBLIC Gratin::Engine Gratin::Nodes PRIVATE GDAL::GDAL)
add_dependencies(gratin-test-support gratin-filters)

# Tests that need no GL context.
add_executable(gratin-unit-tests
    Unit/ImageFileTest.cpp
    Unit/ImageCompareTest.cpp
    Unit/ParameterTest.cpp
    Unit/GraphTest.cpp
    Unit/ShaderHeaderTest.cpp
    Unit/PipelineFileTest.cpp
    Unit/CurveTest.cpp
    Unit/ShaderLogTest.cpp
    Unit/AnimationTest.cpp
    Unit/GroupTest.cpp
    Unit/GraphEditTest.cpp
    Unit/SettingTest.cpp
    Unit/NodeLibraryTest.cpp
    Unit/ImageReaderTest.cpp
    Unit/MeshReaderTest.cpp
    Unit/GltfReaderTest.cpp
    Unit/TerrainReaderTest.cpp
    Unit/VolumeReaderTest.cpp
    Unit/MeshProcessingTest.cpp
    Unit/WriteAccessTest.cpp
)
target_link_libraries(gratin-unit-tests PRIVATE gratin-test-support Gratin::Readers VTK::IOImage VTK::IOXML
                      VTK::CommonDataModel VTK::FiltersGeneral GDAL::GDAL ZLIB::ZLIB
                      GTest::gtest_main)
vtk_module_autoinit(TARGETS gratin-unit-tests MODULES VTK::IOImage VTK::CommonDataModel
                    VTK::FiltersGeneral)
target_compile_definitions(gratin-unit-tests PRIVATE
    GRATIN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Data"
    GRATIN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/Examples")
gtest_discover_tests(gratin-unit-tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS unit)
# Where the shared data must be (CI sets GRATIN_REQUIRE_SHARED_DATA=1), a missing data set fails
# the tests that need it instead of skipping them.
add_test(NAME shared-data.missing-fails-when-required
         COMMAND gratin-unit-tests --gtest_filter=ImageFileSharedData.ChelseaRgb8Png)
set_tests_properties(shared-data.missing-fails-when-required PROPERTIES WILL_FAIL TRUE
    ENVIRONMENT "GRATIN_SHARED_DATA=${CMAKE_CURRENT_BINARY_DIR}/no-shared-data;GRATIN_REQUIRE_SHARED_DATA=1")

add_subdirectory(Plugins)
target_compile_definitions(gratin-unit-tests PRIVATE
    GRATIN_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/Plugins")
add_dependencies(gratin-unit-tests GoodPlugin WrongAbiPlugin ThrowingPlugin NotAPlugin FilePlugin)

add_subdirectory(GL)
add_subdirectory(Cli)
add_subdirectory(Vtk)
if(GRATIN_BUILD_PYTHON)
    add_subdirectory(Python)
endif()
if(GRATIN_BUILD_WORKBENCH)
    add_subdirectory(Workbench)
endif()
add_subdirectory(Fuzz)
if(GRATIN_BUILD_BENCHMARKS)
    add_subdirectory(Benchmarks)
endif()

# The module boundary, proven by the linker: the engine library needs neither Qt nor VTK, even
# indirectly.
add_test(NAME engine.links-no-qt-or-vtk
         COMMAND sh -c "deps=$(ldd \"$1\") || exit 2; echo \"$deps\" | grep -Eiq 'libQt|libvtk' && exit 1; exit 0"
                 -- $<TARGET_FILE:GratinEngine>)

# Engine sub-modules: core links without OpenGL, and every include goes to the same or an earlier
# module (core, gl, generic, io, edit, library), with no include cycle between headers.
add_executable(gratin-core-check CoreCheck.cpp)
target_link_libraries(gratin-core-check PRIVATE GratinEngineCore)
add_test(NAME engine.core-links-without-gl COMMAND gratin-core-check)
add_test(NAME engine.module-dependencies
         COMMAND ${CMAKE_COMMAND} -DENGINE_DIR=${CMAKE_SOURCE_DIR}/Engine
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/EngineModules.cmake)

# The code style is .clang-format's, applied to the whole tree and kept so.
find_program(GRATIN_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME style.clang-format
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DCLANG_FORMAT=${GRATIN_CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckFormat.cmake)
