# A Gratin render in a VTK window whose trackball turns Gratin's camera, with VTK's axes drawn
# over it at the same camera, built against an installed Gratin:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   cmake --build build
#   build/04-InteractiveCamera statue.vtp                 (drag to turn; needs X)
#   build/04-InteractiveCamera statue.vtp window.png 3    (no interaction: 3 turns, a picture)
cmake_minimum_required(VERSION 3.25)
project(InteractiveCamera LANGUAGES C CXX)  # C: VTK's CMake package needs it

find_package(Gratin 0.1 REQUIRED COMPONENTS Vtk)
set(vtk_modules VTK::IOImage VTK::InteractionStyle VTK::RenderingAnnotation
                VTK::RenderingFreeType VTK::RenderingOpenGL2)
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage InteractionStyle RenderingAnnotation
                                         RenderingFreeType RenderingOpenGL2 jsoncpp)
add_executable(04-InteractiveCamera InteractiveCamera.cpp)
target_link_libraries(04-InteractiveCamera PRIVATE Gratin::Vtk ${vtk_modules})
vtk_module_autoinit(TARGETS 04-InteractiveCamera MODULES ${vtk_modules})
