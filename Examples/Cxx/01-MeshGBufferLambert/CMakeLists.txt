# A mesh's g-buffer shaded by a Lambert pass, built in C++ against an installed Gratin:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   cmake --build build
#   build/01-MeshGBufferLambert statue.vtp lambert.png
cmake_minimum_required(VERSION 3.25)
project(MeshGBufferLambert LANGUAGES CXX)

find_package(Gratin 0.1 REQUIRED)
add_executable(01-MeshGBufferLambert MeshGBufferLambert.cpp)
target_link_libraries(01-MeshGBufferLambert PRIVATE Gratin::Nodes)
