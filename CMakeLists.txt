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

# Designated initializers leave fields out on purpose; GCC 12 would warn for each.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_subdirectory(Engine)
add_subdirectory(Nodes)
add_subdirectory(Workbench)

if(GRATIN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(Testing)
endif()
