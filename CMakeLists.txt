cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's CMake config needs it (see DESIGN.md, known traps).
project(Gratin VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GRATIN_BUILD_TESTS "Build the unit, GPU and CLI tests" ON)
option(GRATIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRATIN_BUILD_PYTHON "Build the Python module (pybind11, numpy)" ON)
option(GRATIN_BUILD_WORKBENCH "Build the Qt6 workbench (the command-line tool is always built)" ON)

# Designated initializers leave fields out on purpose; GCC 12 would warn for each.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# Sanitizer and fuzzing builds (CMakePresets.json: "sanitize", "fuzz"; Documentation/reliability.md).
option(GRATIN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRATIN_FUZZ "Build the libFuzzer targets of Testing/Fuzz (clang; implies GRATIN_SANITIZE)" OFF)
if(GRATIN_SANITIZE OR GRATIN_FUZZ)
    # A UB report stops the program, so tests fail on it rather than print and pass.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(GRATIN_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "GRATIN_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
# The node library is lib/gratin/nodes beside bin/ in the build and install trees alike, so the
# libraries go to lib/ (not lib/<multiarch>/), and installed programs find them through RPATH.
set(CMAKE_INSTALL_LIBDIR lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# VTK is found once, here, so that its imported targets (and their own dependencies, such as
# jsoncpp) are visible to Readers/ and to the tests alike. Only Readers/ and tests link it.
# FiltersGeometry merges the blocks of a glTF scene; jsoncpp (VTK's, the one its glTF reader
# uses) lets Readers/ check glTF files before VTK reads them.
set(GRATIN_VTK_MODULES CommonCore CommonDataModel CommonExecutionModel IOImage IOGeometry IOPLY IOXML
                       IOLegacy FiltersCore FiltersGeometry jsoncpp)
# vtkCurvatures, the reference the curvature tests compare with.
set(GRATIN_VTK_TEST_MODULES FiltersGeneral)
# VTK's rendering, linked by the g-buffer and volume benchmarks (their baselines are VTK's mappers)
# and by the tests of the VTK bridge (vtkImageViewer2, test images).
set(GRATIN_VTK_RENDERING_MODULES RenderingCore RenderingOpenGL2 InteractionImage InteractionStyle
                                 ImagingSources FiltersSources RenderingAnnotation RenderingFreeType
                                 RenderingVolume RenderingVolumeOpenGL2)
find_package(VTK 9.1 REQUIRED COMPONENTS ${GRATIN_VTK_MODULES} ${GRATIN_VTK_RENDERING_MODULES}
             ${GRATIN_VTK_TEST_MODULES})
# GDAL reads terrain rasters with their georeferencing and writes GeoTIFF (Readers/ only, and
# the tests that compare with gdaldem).
find_package(GDAL 3.6 CONFIG REQUIRED)
# zlib inflates compressed MetaImage and NRRD data to check it against the header (Readers/).
find_package(ZLIB REQUIRED)
# libjpeg decodes JPEG photos (Readers/; vtkJPEGReader leaks on corrupt files).
find_package(JPEG REQUIRED)
# OpenMesh's halfedge structure for geometry processing on meshes (curvature; Readers/ only).
find_package(OpenMesh REQUIRED)
# SHA-256 of the input files a rendered image records (Nodes/Provenance.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_subdirectory(Engine)
add_subdirectory(Readers)
add_subdirectory(Nodes)
add_subdirectory(Workbench)

# The CMake package: find_package(Gratin) gives Gratin::Engine, Gratin::Nodes and
# gratin_add_plugin() (see Examples/plugin/).
include(CMakePackageConfigHelpers)
set(GRATIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Gratin)
install(EXPORT GratinTargets NAMESPACE Gratin:: DESTINATION ${GRATIN_CMAKE_DIR})
install(EXPORT GratinVtkTargets NAMESPACE Gratin:: DESTINATION ${GRATIN_CMAKE_DIR})
configure_package_config_file(cmake/GratinConfig.cmake.in ${CMAKE_BINARY_DIR}/GratinConfig.cmake
                              INSTALL_DESTINATION ${GRATIN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/GratinConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/GratinConfig.cmake ${CMAKE_BINARY_DIR}/GratinConfigVersion.cmake
              cmake/GratinPlugin.cmake cmake/GratinImageTest.cmake cmake/GratinImageTestRun.cmake
        DESTINATION ${GRATIN_CMAKE_DIR})

if(GRATIN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(Testing)
elseif(GRATIN_FUZZ)
    enable_testing()
    add_subdirectory(Testing/Fuzz)
endif()
