# Google Benchmark programs; each compares with a baseline in the same run (see
# Documentation/performance.md). Not timed in ctest: ctest only runs each once as a smoke test.
find_package(benchmark REQUIRED)

add_executable(gratin-bench-scheduling SchedulingBenchmark.cpp)
target_link_libraries(gratin-bench-scheduling PRIVATE gratin-test-support benchmark::benchmark)

add_executable(gratin-bench-pipeline PipelineBenchmark.cpp GlBenchmarkMain.cpp)
target_link_libraries(gratin-bench-pipeline PRIVATE Gratin::Engine benchmark::benchmark)

find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(gratin-bench-solvers SolverBenchmark.cpp GlBenchmarkMain.cpp)
target_link_libraries(gratin-bench-solvers PRIVATE gratin-test-support benchmark::benchmark Eigen3::Eigen)

add_executable(gratin-bench-meshes MeshLoadBenchmark.cpp GlBenchmarkMain.cpp)
target_link_libraries(gratin-bench-meshes PRIVATE gratin-test-support Gratin::Readers VTK::IOGeometry VTK::IOPLY
                      benchmark::benchmark)
vtk_module_autoinit(TARGETS gratin-bench-meshes MODULES VTK::IOGeometry VTK::IOPLY)
target_compile_definitions(gratin-bench-meshes PRIVATE GRATIN_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")

add_test(NAME benchmark.solvers.smoke
         COMMAND gratin-bench-solvers --benchmark_min_time=0 --benchmark_filter=/64)
add_test(NAME benchmark.scheduling.smoke
         COMMAND gratin-bench-scheduling --benchmark_min_time=0.01)
add_test(NAME benchmark.pipeline.smoke
         COMMAND gratin-bench-pipeline --benchmark_min_time=0 --benchmark_filter=/64/)
set_tests_properties(benchmark.scheduling.smoke benchmark.pipeline.smoke benchmark.solvers.smoke
                     PROPERTIES LABELS benchmark)

add_executable(gratin-bench-workbench WorkbenchBenchmark.cpp)
target_link_libraries(gratin-bench-workbench PRIVATE gratin-workbench-ui benchmark::benchmark)
add_test(NAME benchmark.workbench.smoke
         COMMAND gratin-bench-workbench --benchmark_min_time=0 --benchmark_filter=/64/)
set_tests_properties(benchmark.workbench.smoke PROPERTIES LABELS "benchmark;x11"
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb")
