# A VTK pipeline with a Gratin filter in the middle: PNG reader -> Gratin (the node library's
# unsharp mask) -> vtkImageViewer2, built against an installed Gratin:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   cmake --build build
#   build/02-VtkFilterInAPipeline photo.png window.png      (needs X: xvfb-run -a ...)
cmake_minimum_required(VERSION 3.25)
project(VtkFilterInAPipeline LANGUAGES C CXX)  # C: VTK's CMake package needs it

find_package(Gratin 0.1 REQUIRED COMPONENTS Vtk)
set(vtk_modules VTK::IOImage VTK::InteractionImage VTK::InteractionStyle VTK::RenderingOpenGL2)
# jsoncpp: Debian's VTK rendering modules link it, and only naming it makes VTK find it.
find_package(VTK 9.1 REQUIRED COMPONENTS IOImage InteractionImage InteractionStyle RenderingOpenGL2
                                         jsoncpp)
add_executable(02-VtkFilterInAPipeline VtkFilterInAPipeline.cpp)
target_link_libraries(02-VtkFilterInAPipeline PRIVATE Gratin::Vtk ${vtk_modules})
vtk_module_autoinit(TARGETS 02-VtkFilterInAPipeline MODULES ${vtk_modules})
