# A relief map with a VTK scalar bar as its legend, composited in Gratin, built against an
# installed Gratin:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   cmake --build build
#   build/03-SceneNodeWithScalarBar relief-map.gratin map.png     (needs X: xvfb-run -a ...)
cmake_minimum_required(VERSION 3.25)
project(SceneNodeWithScalarBar LANGUAGES C CXX)  # C: VTK's CMake package needs it

find_package(Gratin 0.1 REQUIRED COMPONENTS Vtk)
set(vtk_modules VTK::RenderingAnnotation VTK::RenderingFreeType VTK::RenderingOpenGL2)
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingAnnotation RenderingFreeType RenderingOpenGL2
                                         jsoncpp)
add_executable(03-SceneNodeWithScalarBar SceneNodeWithScalarBar.cpp)
target_link_libraries(03-SceneNodeWithScalarBar PRIVATE Gratin::Vtk ${vtk_modules})
vtk_module_autoinit(TARGETS 03-SceneNodeWithScalarBar MODULES ${vtk_modules})
