# An out-of-tree Gratin plugin, built against an installed Gratin:
#   cmake -S Examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=/where/gratin/is/installed
#   cmake --build build-plugin
#   GRATIN_NODE_PATH=$PWD/build-plugin gratin render Examples/plugin/vignette.gratin
cmake_minimum_required(VERSION 3.25)
project(GratinVignettePlugin LANGUAGES CXX)

find_package(Gratin 0.1 REQUIRED)
gratin_add_plugin(example-vignette VignettePlugin.cpp)
